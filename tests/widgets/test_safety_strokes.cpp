// Brush strokes are strokes, not dabs: a fast drag (one mouse sample far from the previous) in
// the range image and in the 3D view edits every point along the path between the samples. The
// expected points come from the range image geometry and VTK's own world-to-display mapping.

#include <gtest/gtest.h>

#include <QTest>
#include <algorithm>
#include <cmath>
#include <set>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"
#include "tests/widgets/StudioDatasets.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/rangeview/RangeImageView.h"

namespace lps {
namespace {

// Distance from p to the segment a-b, worked out from the foot of the perpendicular.
double distanceToSegment(QPointF p, QPointF a, QPointF b) {
  const double sx = b.x() - a.x(), sy = b.y() - a.y();
  const double t =
      std::clamp(((p.x() - a.x()) * sx + (p.y() - a.y()) * sy) / (sx * sx + sy * sy), 0.0, 1.0);
  return std::hypot(p.x() - a.x() - t * sx, p.y() - a.y() - t * sy);
}

TEST(StudioBrushStrokes, AFastDragInTheRangeImageEditsEveryPixelAlongThePath) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  Result<Scan> scan = readPointCloud(dir.file("sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan);
  const RangeImage image = projectScan(scan.value(), ProjectionConfig()).image;
  const PanopticLabels original = window->editing()->document()->labels();

  QTest::keyClick(window.get(), Qt::Key_1);
  window->session()->palette()->setCurrentClass(81);  // traffic-sign
  window->session()->setBrushRadius(2.f);
  RangeImageView* view = window->rangeView();
  // One sample at (row 30, column 900), the next at (row 34, column 960): 60 columns at once.
  const QPointF a(900.5, 30.5), b(960.5, 34.5);
  test::sendMouse(view, QEvent::MouseButtonPress, view->pixelCentre(image.pixelIndex(30, 900)),
                  Qt::LeftButton, Qt::LeftButton);
  test::sendMouse(view, QEvent::MouseMove, view->pixelCentre(image.pixelIndex(34, 960)),
                  Qt::NoButton, Qt::LeftButton);
  test::sendMouse(view, QEvent::MouseButtonRelease, view->pixelCentre(image.pixelIndex(34, 960)),
                  Qt::LeftButton, Qt::NoButton);

  // Expected: the closest point of every occupied pixel whose centre is within the radius of the
  // path; between the dabs too.
  std::set<uint32_t> expected;
  int between_dabs = 0;
  for (int p = 0; p < image.pixelCount(); ++p) {
    if (image.pointCountAt(p) == 0) continue;
    const QPointF centre(p % image.width() + 0.5, p / image.width() + 0.5);
    if (distanceToSegment(centre, a, b) > 2.0) continue;
    expected.insert(static_cast<uint32_t>(image.closestPoint(p)));
    const double to_a = std::hypot(centre.x() - a.x(), centre.y() - a.y());
    const double to_b = std::hypot(centre.x() - b.x(), centre.y() - b.y());
    if (to_a > 2.0 && to_b > 2.0) ++between_dabs;
  }
  ASSERT_GT(between_dabs, 100);
  const PanopticLabels& labels = window->editing()->document()->labels();
  for (uint32_t i = 0; i < labels.size(); ++i) {
    if (expected.count(i)) {
      ASSERT_EQ(labels.semantic(i), 81u) << "point " << i << " on the path";
    } else {
      ASSERT_EQ(labels.raw(i), original.raw(i)) << "point " << i << " off the path";
    }
  }
  // One stroke, one undo step.
  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(labels.values(), original.values());
}

TEST(StudioBrushStrokes, AFastDragInThe3DViewEditsEveryPointAlongThePath) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  PointCloudView* cloud = window->cloudView();
  cloud->applyCameraPreset(CameraPreset::kBirdsEye);  // every point in front of the camera
  cloud->renderNow();
  const PanopticLabels original = window->editing()->document()->labels();

  QTest::keyClick(window.get(), Qt::Key_1);
  window->session()->setVisibleOnly(false);  // through: every point under the path, no depth test
  window->session()->palette()->setCurrentClass(81);
  window->session()->setBrushRadius(5.f);  // 20 screen pixels in 3D
  const double radius = 20.0;
  const QRect area = cloud->rect();
  const QPointF a(area.width() * 0.3, area.height() * 0.5);
  const QPointF b(area.width() * 0.7, area.height() * 0.55);
  test::sendMouse(cloud, QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::LeftButton);
  test::sendMouse(cloud, QEvent::MouseMove, b, Qt::NoButton, Qt::LeftButton);
  test::sendMouse(cloud, QEvent::MouseButtonRelease, b, Qt::LeftButton, Qt::NoButton);

  const PanopticLabels& labels = window->editing()->document()->labels();
  int between_dabs = 0;
  for (uint32_t i = 0; i < labels.size(); ++i) {
    const QPointF at = cloud->widgetPositionOf(static_cast<int32_t>(i));
    const double d = distanceToSegment(at, a, b);
    // A pixel of slack either side of the rim, where rounding may go either way.
    if (d < radius - 1.0) {
      ASSERT_EQ(labels.semantic(i), 81u) << "point " << i << " on the path";
      const double to_a = std::hypot(at.x() - a.x(), at.y() - a.y());
      const double to_b = std::hypot(at.x() - b.x(), at.y() - b.y());
      if (to_a > radius + 1.0 && to_b > radius + 1.0) ++between_dabs;
    } else if (d > radius + 1.0) {
      ASSERT_EQ(labels.raw(i), original.raw(i)) << "point " << i << " off the path";
    }
  }
  EXPECT_GT(between_dabs, 100);
}

}  // namespace
}  // namespace lps

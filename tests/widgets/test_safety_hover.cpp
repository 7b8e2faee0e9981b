// The 3D hover marker: a white square in a black frame of a fixed screen size, whatever the
// cloud's point size, read back from the rendered frame (magenta, the old marker, is road's
// colour and vanished on it).

#include <gtest/gtest.h>

#include <QImage>
#include <cmath>

#include "tests/widgets/StudioDatasets.h"
#include "widgets/cloudview/PointCloudView.h"

namespace lps {
namespace {

// Pixels of `colour` in the square of half-width `reach` around `centre`.
int countAround(const QImage& frame, QPoint centre, int reach, const QColor& colour) {
  int n = 0;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const QPoint p = centre + QPoint(dx, dy);
      n += frame.valid(p) && frame.pixelColor(p) == colour;
    }
  }
  return n;
}

TEST(StudioHoverMarker, IsAWhiteSquareInABlackFrameOfOneSizeForEveryPointSize) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  PointCloudView* cloud = window->cloudView();
  cloud->applyCameraPreset(CameraPreset::kBirdsEye);
  // A road point (magenta in the SemanticKITTI colours) near the middle of the view.
  const PanopticLabels& labels = window->editing()->document()->labels();
  const QPoint middle = cloud->rect().center();
  int32_t hovered = -1;
  double best = 1e9;
  for (uint32_t i = 0; i < labels.size(); ++i) {
    if (labels.semantic(i) != 40) continue;
    const QPointF at = cloud->widgetPositionOf(static_cast<int32_t>(i));
    const double d = std::hypot(at.x() - middle.x(), at.y() - middle.y());
    if (d < best) best = d, hovered = static_cast<int32_t>(i);
  }
  ASSERT_GE(hovered, 0);
  ASSERT_LT(best, 200.0);
  const qreal ratio = cloud->devicePixelRatioF();
  for (double point_size : {2.0, 10.0}) {
    cloud->setPointSize(point_size);
    cloud->setHighlightedPoints({hovered});
    cloud->renderNow();
    const QImage frame = cloud->grabFramebuffer();
    const QPointF at = cloud->widgetPositionOf(hovered) * ratio;
    const QPoint centre(static_cast<int>(at.x()), static_cast<int>(at.y()));
    // The 7 px core is white (give or take a pixel of rounding), the ring out to 13 px black.
    const int white = countAround(frame, centre, 8, QColor(255, 255, 255));
    EXPECT_GE(white, 36) << "point size " << point_size;
    EXPECT_LE(white, 64) << "point size " << point_size;
    EXPECT_EQ(frame.pixelColor(centre), QColor(255, 255, 255)) << "point size " << point_size;
    const int black = countAround(frame, centre, 7, QColor(0, 0, 0));
    EXPECT_GE(black, 13 * 13 - 64 - 30) << "point size " << point_size;
    EXPECT_EQ(countAround(frame, centre, 3, QColor(255, 0, 255)), 0) << "no magenta marker";
  }
}

}  // namespace
}  // namespace lps

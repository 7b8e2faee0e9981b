// Issue 19, item 7: the range image shows one column per screen pixel by default (fitting 2048
// columns into a 1000-pixel pane made the brush 2.5 pixels wide), scrolls horizontally, follows
// a point picked in the 3D view, and keeps fit-to-width as a choice (W).

#include <gtest/gtest.h>

#include <QScrollBar>
#include <QTest>
#include <cmath>

#include "model/viewing/CameraPresets.h"
#include "tests/widgets/AnnotatorTestSupport.h"
#include "widgets/cloudview/PointCloudView.h"

namespace lps {
namespace {

TEST(StudioRangeScale, OneColumnPerPixelScrollsToThe3DPickAndFitToWidthIsAChoice) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  RangeImageView* view = window->rangeView();
  auto* scroll = window->findChild<QScrollBar*>("RangeImageScrollBar");
  ASSERT_NE(scroll, nullptr);
  const int w = view->imageWidth();
  ASSERT_EQ(w, 2048);
  ASSERT_LT(view->width(), w) << "the pane is narrower than the image";

  // One screen pixel per column: a pixel's rectangle is exactly 1 wide, the brush's half-width
  // (radius + 0.5) columns.
  EXPECT_EQ(view->scaleMode(), RangeScale::kWholePixels);
  EXPECT_DOUBLE_EQ(view->columnScale(), 1.0);
  EXPECT_DOUBLE_EQ(view->pixelCentre(101).x() - view->pixelCentre(100).x(), 1.0);
  // The scroll bar covers the image: its page is the pane, its range the rest.
  ASSERT_TRUE(scroll->isVisible());
  EXPECT_EQ(scroll->pageStep(), view->width());
  EXPECT_EQ(scroll->maximum(), w - view->width());
  // Scrolling with the bar moves the image under the pane.
  scroll->setValue(0);
  EXPECT_DOUBLE_EQ(view->pixelCentre(0).x(), 0.5);
  scroll->setValue(scroll->maximum());
  EXPECT_DOUBLE_EQ(view->pixelCentre(w - 1).x(), view->width() - 0.5);

  // A point picked in the 3D view: the range image scrolls to its column.
  PointCloudView* cloud = window->cloudView();
  cloud->applyCameraPreset(CameraPreset::kBirdsEye);
  cloud->renderNow();
  const Scan& scan = window->currentScan()->scan;
  int32_t target = -1;  // the highest point of a patch ahead: nothing over it from above
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const LidarPoint& p = scan.points[i];
    if (p.x > 8 && p.x < 12 && std::abs(p.y) < 3 && (target < 0 || p.z > scan.points[target].z)) {
      target = static_cast<int32_t>(i);
    }
  }
  ASSERT_GE(target, 0);
  const int pixel = window->currentScan()->image.pixelOfPoint(static_cast<std::size_t>(target));
  ASSERT_GE(pixel, 0);
  // Scrolled to the end that does not show it.
  scroll->setValue(pixel % w < w / 2 ? scroll->maximum() : 0);
  auto on_screen = [&] {
    const double x = view->pixelCentre(pixel).x();
    return x >= 0 && x <= view->width();
  };
  ASSERT_FALSE(on_screen());
  const QPointF pos = cloud->widgetPositionOf(target);
  ASSERT_TRUE(cloud->rect().contains(pos.toPoint()));
  test::sendMouse(cloud, QEvent::MouseButtonPress, pos, Qt::LeftButton, Qt::LeftButton);
  test::sendMouse(cloud, QEvent::MouseButtonRelease, pos, Qt::LeftButton, Qt::NoButton);
  ASSERT_EQ(view->selectedPixels(), std::vector<int>{pixel});
  EXPECT_TRUE(on_screen()) << "column " << pixel % w << " at x " << view->pixelCentre(pixel).x();
  EXPECT_EQ(scroll->value(), static_cast<int>(std::lround(view->horizontalOffset())));

  // W: fit to width (no scroll bar), W again: back to whole pixels.
  window->activateWindow();
  QTest::keyClick(window.get(), Qt::Key_W);
  EXPECT_EQ(view->scaleMode(), RangeScale::kFitWidth);
  EXPECT_DOUBLE_EQ(view->columnScale(), view->width() / static_cast<double>(w));
  EXPECT_FALSE(scroll->isVisible());
  QTest::keyClick(window.get(), Qt::Key_W);
  EXPECT_EQ(view->scaleMode(), RangeScale::kWholePixels);
  EXPECT_DOUBLE_EQ(view->columnScale(), 1.0);
  EXPECT_TRUE(scroll->isVisible());
}

}  // namespace
}  // namespace lps

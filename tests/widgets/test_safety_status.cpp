// The status bar names the active tool and brush radius, and the hovered pixel's class follows an
// edit at once (before, it showed the labels the scan was loaded with until the mouse moved).

#include <gtest/gtest.h>

#include <QAction>
#include <QTest>

#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"
#include "tests/widgets/StudioDatasets.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/studio/StudioStatusBar.h"

namespace lps {
namespace {

TEST(StudioStatusBarInfo, NamesTheToolAndRadiusAndFollowsAnEditUnderTheCursor) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  StudioStatusBar* status = window->studioStatusBar();

  QTest::keyClick(window.get(), Qt::Key_1);
  EXPECT_EQ(status->toolText(),
            QString("tool: brush, radius %1 px").arg(double(window->brushRadius())));
  QTest::keyClick(window.get(), Qt::Key_BracketRight);
  EXPECT_EQ(status->toolText(),
            QString("tool: brush, radius %1 px").arg(double(window->brushRadius())));
  QTest::keyClick(window.get(), Qt::Key_2);
  EXPECT_EQ(status->toolText(), "tool: polygon");
  QTest::keyClick(window.get(), Qt::Key_0);
  EXPECT_EQ(status->toolText(), "tool: navigate");

  // Hover an occupied pixel in navigate mode; then its point becomes traffic-sign.
  Result<Scan> scan = readPointCloud(dir.file("sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan);
  const RangeImage image = projectScan(scan.value(), ProjectionConfig()).image;
  int pixel = image.pixelIndex(40, 1000);
  while (image.pointCountAt(pixel) == 0) ++pixel;
  const uint32_t point = static_cast<uint32_t>(image.closestPoint(pixel));
  ASSERT_NE(window->editing()->document()->labels().semantic(point), 81u);
  RangeImageView* view = window->rangeView();
  test::sendMouse(view, QEvent::MouseMove, view->pixelCentre(pixel), Qt::NoButton, Qt::NoButton);
  ASSERT_TRUE(status->cursorText().contains(QString("point %1,").arg(point)))
      << status->cursorText().toStdString();
  EXPECT_FALSE(status->cursorText().contains("traffic-sign"));
  window->palette()->setCurrentClass(81);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {point});
  EXPECT_TRUE(status->cursorText().contains("traffic-sign (81)"))
      << status->cursorText().toStdString();
}

QAction* actionStartingWith(MainWindow& window, const QString& start) {
  for (QAction* a : window.findChildren<QAction*>()) {
    if (a->text().startsWith(start)) return a;
  }
  return nullptr;
}

TEST(StudioStatusBarInfo, ColourModesSayWhatTheyNeedOnlyWhileTheScanLacksIt) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  QAction* confidence = actionStartingWith(*window, "&Confidence");
  QAction* error = actionStartingWith(*window, "&Error");
  ASSERT_NE(confidence, nullptr);
  ASSERT_NE(error, nullptr);
  EXPECT_EQ(confidence->text(), "&Confidence (needs a model)");
  EXPECT_EQ(error->text(), "&Error (needs labels and a prediction)");
  EXPECT_FALSE(confidence->isEnabled());
  // A prediction with confidence arrives: both modes are there, their names plain.
  const PanopticLabels prediction = window->editing()->document()->labels();
  ASSERT_TRUE(window->attachPrediction(0, prediction, std::vector<float>(prediction.size(), 0.5f)));
  EXPECT_EQ(confidence->text(), "&Confidence");
  EXPECT_EQ(error->text(), "&Error");
  EXPECT_TRUE(confidence->isEnabled());
  EXPECT_TRUE(error->isEnabled());
}

}  // namespace
}  // namespace lps

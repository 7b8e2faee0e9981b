// The status bar names the active tool and brush radius, and the hovered pixel's text follows an
// edit, an undo and a filter at once with the mouse still (before, it showed what was true when
// the mouse last moved); in confidence mode it names the predicted class and its confidence, and
// it says when the hovered point is hidden by a filter. The colour-mode entries of the menu and
// the tool bar say what they need only while the scan lacks it.

#include <gtest/gtest.h>

#include <QAction>
#include <QCheckBox>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QWheelEvent>

#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"
#include "tests/widgets/StudioDatasets.h"
#include "widgets/classes/ClassPanelDock.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/EditFilterDock.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/window/StudioStatusBar.h"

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
            QString("tool: brush, radius %1 px").arg(double(window->session()->brushRadius())));
  QTest::keyClick(window.get(), Qt::Key_BracketRight);
  EXPECT_EQ(status->toolText(),
            QString("tool: brush, radius %1 px").arg(double(window->session()->brushRadius())));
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
  window->session()->palette()->setCurrentClass(81);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {point});
  EXPECT_TRUE(status->cursorText().contains("traffic-sign (81)"))
      << status->cursorText().toStdString();
}

// An occupied pixel of the first real scan near row 40, column 1000, and its closest point.
struct HoverTarget {
  int pixel = -1;
  uint32_t point = 0;
};

HoverTarget occupiedPixel(const test::TempDir& dir) {
  Result<Scan> scan = readPointCloud(dir.file("sequences/00/velodyne/000000.bin"));
  EXPECT_TRUE(scan);
  if (!scan) return {};
  const RangeImage image = projectScan(scan.value(), ProjectionConfig()).image;
  HoverTarget target;
  target.pixel = image.pixelIndex(40, 1000);
  while (image.pointCountAt(target.pixel) == 0) ++target.pixel;
  target.point = static_cast<uint32_t>(image.closestPoint(target.pixel));
  return target;
}

void hover(MainWindow& window, int pixel) {
  RangeImageView* view = window.rangeView();
  test::sendMouse(view, QEvent::MouseMove, view->pixelCentre(pixel), Qt::NoButton, Qt::NoButton);
}

// "car (10)": how the status bar names a raw class.
QString className(const MainWindow& window, uint32_t raw) {
  return QString("%1 (%2)").arg(QString::fromStdString(window.schema().rawName(raw))).arg(raw);
}

TEST(StudioStatusBarInfo, AFillAndAnUndoUnderTheStillMouseShowAtOnce) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  StudioStatusBar* status = window->studioStatusBar();
  const HoverTarget target = occupiedPixel(dir);
  const AnnotationDocument* doc = window->editing()->document();
  const uint32_t before = doc->labels().semantic(target.point);
  ASSERT_NE(before, 81u);

  QTest::keyClick(window.get(), Qt::Key_4);  // region fill
  hover(*window, target.pixel);
  ASSERT_TRUE(status->cursorText().contains(
      QString("point %1, %2").arg(target.point).arg(className(*window, before))))
      << status->cursorText().toStdString();
  window->session()->palette()->setCurrentClass(81);
  // A click where the mouse is: press and release, no move.
  RangeImageView* view = window->rangeView();
  const QPointF at = view->pixelCentre(target.pixel);
  test::sendMouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  test::sendMouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
  ASSERT_EQ(doc->labels().semantic(target.point), 81u) << "the fill reached the hovered point";
  EXPECT_TRUE(
      status->cursorText().contains(QString("point %1, traffic-sign (81)").arg(target.point)))
      << status->cursorText().toStdString();

  // With a prediction preview over the labels (pre-labelling's "show prediction"), an undo under
  // the still mouse shows the class it brought back.
  const PanopticLabels prediction = doc->labels();
  ASSERT_TRUE(window->attachPrediction(0, prediction, std::vector<float>(prediction.size(), 0.5f)));
  window->setDisplayOverride(std::make_shared<const PanopticLabels>(prediction), {});
  hover(*window, target.pixel);
  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
  ASSERT_EQ(window->editing()->document()->labels().semantic(target.point), before);
  EXPECT_TRUE(status->cursorText().contains(
      QString("point %1, %2").arg(target.point).arg(className(*window, before))))
      << status->cursorText().toStdString();
}

TEST(StudioStatusBarInfo, ConfidenceModeNamesThePredictedClassAndItsConfidence) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  StudioStatusBar* status = window->studioStatusBar();
  const HoverTarget target = occupiedPixel(dir);
  const AnnotationDocument* doc = window->editing()->document();
  const uint32_t labelled = doc->labels().semantic(target.point);
  hover(*window, target.pixel);
  ASSERT_TRUE(status->cursorText().contains(QString("point %1,").arg(target.point)));

  // Every point predicted as car, except the even ones as bicycle; confidence from the index.
  PanopticLabels prediction = doc->labels();
  std::vector<float> confidence(prediction.size());
  for (std::size_t i = 0; i < prediction.size(); ++i) {
    prediction.set(i, i % 2 ? 10 : 11, 0);
    confidence[i] = static_cast<float>(i % 1000) / 1000.f;
  }
  const uint32_t predicted = target.point % 2 ? 10u : 11u;
  ASSERT_NE(predicted, labelled);
  const QString expected = QString("predicted %1, confidence %2")
                               .arg(className(*window, predicted))
                               .arg(double(target.point % 1000) / 1000.0, 0, 'f', 3);
  // The prediction arrives with the mouse still: the pixel stays hovered.
  ASSERT_TRUE(window->attachPrediction(0, prediction, confidence));
  EXPECT_TRUE(status->cursorText().contains(QString("point %1,").arg(target.point)))
      << "the hover survives the prediction: " << status->cursorText().toStdString();
  EXPECT_FALSE(status->cursorText().contains("predicted")) << "semantic mode: the labels only";
  QTest::keyClick(window.get(), Qt::Key_5, Qt::AltModifier);  // colour by confidence
  ASSERT_EQ(window->colourMode(), ColourMode::kConfidence);
  EXPECT_TRUE(status->cursorText().contains(expected))
      << status->cursorText().toStdString() << " lacks " << expected.toStdString();
  // The labels stay in the text: they are what an edit changes.
  EXPECT_TRUE(status->cursorText().contains(className(*window, labelled)));
}

TEST(StudioStatusBarInfo, SaysWhenTheHoveredPointIsHiddenByAFilter) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  StudioStatusBar* status = window->studioStatusBar();
  const HoverTarget target = occupiedPixel(dir);
  const uint32_t raw = window->editing()->document()->labels().semantic(target.point);
  ASSERT_NE(raw, 0u) << "a labelled point: the unlabelled-only filter hides it";
  hover(*window, target.pixel);
  EXPECT_FALSE(status->cursorText().contains("hidden")) << status->cursorText().toStdString();

  // Its class switched off in the Classes panel, the mouse still.
  window->classPanel()->setClassVisible(raw, false);
  EXPECT_TRUE(status->cursorText().contains("hidden: class switched off"))
      << status->cursorText().toStdString();
  window->classPanel()->setClassVisible(raw, true);
  EXPECT_FALSE(status->cursorText().contains("hidden")) << status->cursorText().toStdString();

  // "Only unlabelled points" in the Edit filters dock.
  QCheckBox* unlabelled_only = nullptr;
  for (QCheckBox* box : window->session()->editFilters()->findChildren<QCheckBox*>()) {
    if (box->text() == "Only unlabelled points") unlabelled_only = box;
  }
  ASSERT_NE(unlabelled_only, nullptr);
  unlabelled_only->click();
  EXPECT_TRUE(status->cursorText().contains("hidden by the edit filters"))
      << status->cursorText().toStdString();
  unlabelled_only->click();
  EXPECT_FALSE(status->cursorText().contains("hidden")) << status->cursorText().toStdString();
}

TEST(StudioStatusBarInfo, ToolTextFollowsTheWheelAndTheMenu) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  StudioStatusBar* status = window->studioStatusBar();
  EXPECT_EQ(status->toolText(), "tool: navigate") << "named before any tool was chosen";
  QTest::keyClick(window.get(), Qt::Key_1);
  const float radius = window->session()->brushRadius();
  EXPECT_EQ(status->toolText(), QString("tool: brush, radius %1 px").arg(double(radius)));
  // Ctrl+wheel over the range image: two notches up.
  RangeImageView* view = window->rangeView();
  const QPointF at(view->width() / 2.0, view->height() / 2.0);
  QWheelEvent wheel(at, view->mapToGlobal(at.toPoint()), QPoint(), QPoint(0, 240), Qt::NoButton,
                    Qt::ControlModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view, &wheel);
  ASSERT_EQ(window->session()->brushRadius(), radius + 2);
  EXPECT_EQ(status->toolText(), QString("tool: brush, radius %1 px").arg(double(radius + 2)));
  for (QAction* a : window->findChildren<QAction*>()) {
    if (a->text() == "Region &fill (range image)") a->trigger();
  }
  EXPECT_EQ(status->toolText(), "tool: fill");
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

// The tool bar's buttons read like the menu and follow the scan on screen: a scan switch to a
// scan without a prediction brings the requirement back, and going back drops it again.
TEST(StudioStatusBarInfo, ToolBarColourModesFollowTheScanOnScreen) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 2);
  auto window = test::openStudio(dir.path(), StudioOptions());
  auto* bar = window->findChild<QToolBar*>("MainToolBar");
  ASSERT_NE(bar, nullptr);
  QAction* confidence = actionStartingWith(*window, "&Confidence");
  QAction* error = actionStartingWith(*window, "&Error");
  ASSERT_NE(confidence, nullptr);
  ASSERT_NE(error, nullptr);
  auto button = [bar](QAction* action) {
    QWidget* w = bar->widgetForAction(action);
    auto* b = qobject_cast<QToolButton*>(w);
    return b ? b->text() : QString("no button");
  };
  EXPECT_EQ(button(confidence), "Confidence (needs a model)");
  EXPECT_EQ(button(error), "Error (needs labels and a prediction)");
  const PanopticLabels prediction = window->editing()->document()->labels();
  ASSERT_TRUE(window->attachPrediction(0, prediction, std::vector<float>(prediction.size(), 0.5f)));
  EXPECT_EQ(button(confidence), "Confidence");
  EXPECT_EQ(button(error), "Error");
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  EXPECT_EQ(button(confidence), "Confidence (needs a model)");
  window->showScan(0);
  ASSERT_TRUE(test::waitForScan(*window, shown, 0));
  EXPECT_EQ(button(confidence), "Confidence") << "scan 0 keeps its prediction";
  EXPECT_EQ(button(error), "Error");
}

// An unlabelled scan (no label file) that got a prediction: the editor's all-unlabelled start is
// nothing to compare the prediction with, so the error mode stays off and says why (it was
// offered, and coloured every point "correct").
TEST(StudioStatusBarInfo, AnUnlabelledScanWithAPredictionOffersNoErrorMode) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_RUN_DATA();
  test::TempDir dir;
  test::copyRunScans(dir, 4);  // labels for 0-2 only
  auto window = test::openStudio(dir.path(), StudioOptions());
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  window->showScan(3);
  ASSERT_TRUE(test::waitForScan(*window, shown, 3));
  ASSERT_FALSE(window->catalogue()->state(3).labelled);
  QAction* confidence = actionStartingWith(*window, "&Confidence");
  QAction* error = actionStartingWith(*window, "&Error");
  ASSERT_NE(confidence, nullptr);
  ASSERT_NE(error, nullptr);
  const std::size_t n = window->currentScan()->pointCount();
  PanopticLabels prediction(std::vector<uint32_t>(n, PanopticLabels::compose(40, 0)));
  ASSERT_TRUE(window->attachPrediction(3, prediction, std::vector<float>(n, 0.5f)));
  EXPECT_EQ(confidence->text(), "&Confidence");
  EXPECT_TRUE(confidence->isEnabled());
  EXPECT_EQ(error->text(), "&Error (needs labels and a prediction)");
  EXPECT_FALSE(error->isEnabled());
  QTest::keyClick(window.get(), Qt::Key_6, Qt::AltModifier);
  EXPECT_NE(window->colourMode(), ColourMode::kError);

  // Once the scan is labelled and saved, its labels are there to compare with.
  window->session()->palette()->setCurrentClass(40);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {0, 1, 2});
  ASSERT_TRUE(window->session()->saveLabels());
  EXPECT_EQ(error->text(), "&Error");
  EXPECT_TRUE(error->isEnabled());
}

// A long status text (a save into a deeply nested folder names the whole path) is cut in the
// status bar, its whole text in the tooltip: it widened the window past the screen, pushing the
// class panel and the end of the status bar off it.
TEST(StudioStatusBarInfo, ALongMessageDoesNotWidenTheWindow) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  ASSERT_TRUE(QTest::qWaitFor([&] { return window->width() == 1400; }));
  std::string deep = dir.file("out");
  for (int k = 0; k < 8; ++k) deep += "/a-rather-long-folder-name-for-the-output-dataset";
  window->session()->palette()->setCurrentClass(30);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {5, 6});
  ASSERT_TRUE(window->session()->saveLabelsToDataset(QString::fromStdString(deep)));
  StudioStatusBar* status = window->studioStatusBar();
  ASSERT_TRUE(status->warningText().contains(QString::fromStdString(deep)));
  // The layout request that would widen the window runs from the event loop.
  QCoreApplication::sendPostedEvents();
  QApplication::processEvents();
  EXPECT_LE(window->width(), 1400);
  EXPECT_LE(window->minimumSizeHint().width(), 1400);
}

}  // namespace
}  // namespace lps

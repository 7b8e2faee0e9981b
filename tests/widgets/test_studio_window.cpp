// The lps-studio window on the real SemanticKITTI sequence, with real widgets and a real VTK
// render window (run under xvfb-run). Expected values come from the model code called directly,
// not from the window.

#include <gtest/gtest.h>

#include <QApplication>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QTreeWidget>
#include <filesystem>
#include <set>

#include "model/colouring/PointColouring.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"
#include "model/viewing/PixelLinks.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/classes/ClassPanelDock.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/loading/ScanLoader.h"
#include "widgets/navigator/ScanNavigatorDock.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/window/ErrorReporter.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

const char* kScan0 = "semantickitti/sequences/00/velodyne/000000.bin";
const char* kLabels0 = "semantickitti/sequences/00/labels/000000.label";

// The scan as the model sees it, computed without the window.
struct Reference {
  Scan scan;
  PanopticLabels labels;
  RangeImage image;
};

Reference reference() {
  Reference r;
  Result<Scan> scan = readPointCloud(test::sharedData(kScan0));
  EXPECT_TRUE(scan.isOk());
  r.scan = scan.value();
  Result<PanopticLabels> labels = readLabelFile(test::sharedData(kLabels0), r.scan.size());
  EXPECT_TRUE(labels.isOk());
  r.labels = labels.value();
  r.image = projectScan(r.scan, ProjectionConfig()).image;
  return r;
}

Rgb pixelOf(const QImage& image, int pixel) {
  const QColor c = image.pixelColor(pixel % image.width(), pixel / image.width());
  return Rgb{static_cast<uint8_t>(c.red()), static_cast<uint8_t>(c.green()),
             static_cast<uint8_t>(c.blue())};
}

void sendMouse(QWidget* widget, QEvent::Type type, QPointF pos, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
  QMouseEvent event(type, pos, widget->mapToGlobal(pos.toPoint()), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(widget, &event);
}

class StudioWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    LPS_REQUIRE_DISPLAY();
    LPS_REQUIRE_SHARED_DATA();
    window_ = std::make_unique<LpsStudioWindow>(
        test::studioSchema(), StudioOptions().useSettings(false).errorDialogs(false));
    window_->resize(1400, 900);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    // Xvfb has no window manager to activate the window; window shortcuts need an active one.
    QApplication::setActiveWindow(window_.get());
    shown_ = std::make_unique<QSignalSpy>(window_.get(), &MainWindow::scanShown);
    ASSERT_TRUE(window_->openPath(QString::fromStdString(test::sharedData("semantickitti"))));
    ASSERT_TRUE(test::waitForScan(*window_, *shown_, 0));
  }

  std::unique_ptr<MainWindow> window_;
  std::unique_ptr<QSignalSpy> shown_;
};

TEST_F(StudioWindowTest, OpensTheRealSequenceAndShowsItsFirstScan) {
  const Reference ref = reference();
  EXPECT_EQ(window_->navigator()->scanCount(), 3);
  EXPECT_EQ(window_->navigator()->statusText(1), "labelled");
  EXPECT_EQ(window_->currentScan()->pointCount(), ref.scan.size());
  EXPECT_EQ(window_->studioStatusBar()->scanText(), "00/000000");
  EXPECT_EQ(window_->studioStatusBar()->pointsText(),
            QString("%L1 points").arg(qulonglong(ref.scan.size())));
  EXPECT_EQ(window_->rangeView()->imageHeight(), 64);
  EXPECT_EQ(window_->rangeView()->imageWidth(), 2048);
  EXPECT_EQ(window_->cloudView()->shownPointIds().size(), ref.scan.size());
  EXPECT_GT(window_->cloudView()->boxCount(), 0u);  // the scan has labelled cars
  EXPECT_EQ(window_->colourMode(), ColourMode::kSemantic);
  EXPECT_EQ(window_->classPanel()->countText(40),
            QString::number(countPointsPerClass(ref.labels).at(40)));
}

TEST_F(StudioWindowTest, NavigatesWithArrowKeysAndJumpAndPrefetchesNeighbours) {
  QTest::keyClick(window_.get(), Qt::Key_Right);
  ASSERT_TRUE(test::waitForScan(*window_, *shown_, 1));
  EXPECT_EQ(window_->currentScan()->pointCount(), 124605u);
  EXPECT_EQ(window_->navigator()->current(), 1);
  QTest::keyClick(window_.get(), Qt::Key_Left);
  ASSERT_TRUE(test::waitForScan(*window_, *shown_, 0));
  EXPECT_EQ(window_->currentScan()->pointCount(), 124668u);
  auto* jump = window_->navigator()->findChild<QSpinBox*>();
  ASSERT_NE(jump, nullptr);
  jump->setValue(2);
  ASSERT_TRUE(test::waitForScan(*window_, *shown_, 2));
  EXPECT_EQ(window_->currentScan()->pointCount(), 124478u);
  EXPECT_EQ(window_->studioStatusBar()->scanText(), "00/000002");
  // The arrows step through scans even while the scan list has the keyboard focus.
  auto* tree = window_->navigator()->findChild<QTreeWidget*>();
  ASSERT_NE(tree, nullptr);
  tree->setFocus();
  QTest::keyClick(tree, Qt::Key_Left);
  ASSERT_TRUE(test::waitForScan(*window_, *shown_, 1));
  QTest::keyClick(tree, Qt::Key_Right);
  ASSERT_TRUE(test::waitForScan(*window_, *shown_, 2));
  // Scan 1 is the neighbour of 2: prefetched once the loader is idle.
  if (window_->loader()->isLoading()) {
    QSignalSpy idle(window_->loader(), &ScanLoader::idle);
    ASSERT_TRUE(idle.wait(30000));
  }
  EXPECT_TRUE(window_->loader()->isCached(1));
  // Already cached: showing it is immediate.
  window_->showScan(1);
  EXPECT_EQ(window_->currentIndex(), 1);
}

TEST_F(StudioWindowTest, ColourModesPaintSchemaAndRampColours) {
  const Reference ref = reference();
  const LabelSchema schema = test::studioSchema();
  auto check = [&](ColourMode mode, auto expected_colour) {
    window_->setColourMode(mode);
    ASSERT_EQ(window_->colourMode(), mode);
    const QImage& image = window_->rangeView()->image();
    int checked = 0;
    for (int p = 0; p < ref.image.pixelCount(); p += 7) {
      const int32_t i = ref.image.closestPoint(p);
      const Rgb expected = i < 0 ? Rgb{0, 0, 0} : expected_colour(i);
      ASSERT_EQ(pixelOf(image, p), expected) << colourModeName(mode) << " pixel " << p;
      checked += i >= 0;
    }
    EXPECT_GT(checked, 10000);
  };
  check(ColourMode::kSemantic, [&](int32_t i) { return schema.rawColour(ref.labels.semantic(i)); });
  check(ColourMode::kInstance,
        [&](int32_t i) { return instanceColour(ref.labels.semantic(i), ref.labels.instance(i)); });
  check(ColourMode::kRange,
        [&](int32_t i) { return rampColour(ref.scan.points[i].range() / 50.f); });
  check(ColourMode::kIntensity,
        [&](int32_t i) { return rampColour(ref.scan.points[i].intensity); });
  // No model has run: confidence and error cannot be chosen.
  EXPECT_FALSE(window_->isColourModeEnabled(ColourMode::kConfidence));
  EXPECT_FALSE(window_->isColourModeEnabled(ColourMode::kError));
  window_->setColourMode(ColourMode::kError);
  EXPECT_EQ(window_->colourMode(), ColourMode::kIntensity);
}

TEST_F(StudioWindowTest, AttachedPredictionEnablesErrorColours) {
  const Reference ref = reference();
  test::TempDir dir;
  // The ground truth with every road point predicted as sidewalk.
  PanopticLabels prediction = ref.labels;
  for (std::size_t i = 0; i < prediction.size(); ++i) {
    if (prediction.semantic(i) == 40) prediction.set(i, 48, 0);
  }
  ASSERT_TRUE(writeLabelFile(dir.file("pred.label"), prediction));
  ASSERT_TRUE(window_->attachPrediction(QString::fromStdString(dir.file("pred.label"))));
  EXPECT_TRUE(window_->isColourModeEnabled(ColourMode::kError));
  EXPECT_EQ(window_->navigator()->statusText(0), "labelled, predicted");
  window_->setColourMode(ColourMode::kError);
  const ColouringOptions options;
  const QImage& image = window_->rangeView()->image();
  for (int p = 0; p < ref.image.pixelCount(); p += 5) {
    const int32_t i = ref.image.closestPoint(p);
    if (i < 0) continue;
    const Rgb expected =
        ref.labels.semantic(i) == 40 ? options.wrong_colour : options.correct_colour;
    ASSERT_EQ(pixelOf(image, p), expected) << "pixel " << p;
  }
  // A prediction of the wrong length is refused with the file named.
  const PanopticLabels short_prediction(std::vector<uint32_t>(10, 40));
  ASSERT_TRUE(writeLabelFile(dir.file("short.label"), short_prediction));
  EXPECT_FALSE(window_->attachPrediction(QString::fromStdString(dir.file("short.label"))));
  EXPECT_TRUE(window_->errors()->lastFile().endsWith("short.label"));
}

TEST_F(StudioWindowTest, HoveringAPixelHighlightsAllItsPointsIn3D) {
  const Reference ref = reference();
  const LabelSchema schema = test::studioSchema();
  // A pixel with hidden points behind the closest one, in the middle of the image.
  int pixel = -1;
  for (int p = 30 * 2048 + 1000; p < ref.image.pixelCount(); ++p) {
    if (ref.image.pointCountAt(p) >= 3) {
      pixel = p;
      break;
    }
  }
  ASSERT_GE(pixel, 0);
  const std::vector<int32_t> expected(ref.image.pointsAtBegin(pixel), ref.image.pointsAtEnd(pixel));

  RangeImageView* view = window_->rangeView();
  view->setZoom(8.0, view->pixelCentre(pixel));  // make the pixel a comfortable target
  const QPointF centre = view->pixelCentre(pixel);
  ASSERT_TRUE(view->rect().contains(centre.toPoint()));
  ASSERT_EQ(view->pixelAt(centre), pixel);
  sendMouse(view, QEvent::MouseMove, centre, Qt::NoButton, Qt::NoButton);

  EXPECT_EQ(window_->selection()->hoveredPixel(), pixel);
  EXPECT_EQ(view->hoverMarker(), pixel);
  EXPECT_EQ(window_->cloudView()->highlightedPointIds(), expected);
  const QString info = window_->studioStatusBar()->cursorText();
  const int32_t closest = expected.front();
  EXPECT_TRUE(info.contains(QString("point %1,").arg(closest))) << info.toStdString();
  EXPECT_TRUE(info.contains(QString::fromStdString(schema.rawName(ref.labels.semantic(closest)))))
      << info.toStdString();
  EXPECT_TRUE(info.contains(QString("instance %1").arg(ref.labels.instance(closest))));
  EXPECT_TRUE(info.contains(
      QString("range %1 m").arg(double(ref.scan.points[closest].range()), 0, 'f', 2)));
  EXPECT_TRUE(info.contains(QString("%1 hidden behind").arg(expected.size() - 1)));

  // Leaving the image clears the highlight.
  QEvent leave(QEvent::Leave);
  QApplication::sendEvent(view, &leave);
  EXPECT_TRUE(window_->cloudView()->highlightedPointIds().empty());
}

TEST_F(StudioWindowTest, ClickingAPixelSelectsItsPointsInBothViews) {
  const Reference ref = reference();
  const int pixel = ref.image.pixelOfPoint(5000);
  ASSERT_GE(pixel, 0);
  RangeImageView* view = window_->rangeView();
  view->setZoom(8.0, view->pixelCentre(pixel));
  const QPointF centre = view->pixelCentre(pixel);
  sendMouse(view, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
  sendMouse(view, QEvent::MouseButtonRelease, centre, Qt::LeftButton, Qt::NoButton);
  const std::vector<int32_t> expected(ref.image.pointsAtBegin(pixel), ref.image.pointsAtEnd(pixel));
  EXPECT_EQ(window_->selection()->selectedPoints(), expected);
  EXPECT_EQ(window_->cloudView()->selectedPointIds(), expected);
  EXPECT_EQ(view->selectedPixels(), std::vector<int>{pixel});
}

TEST_F(StudioWindowTest, PickingAPointIn3DMarksItsPixel) {
  const Reference ref = reference();
  PointCloudView* cloud = window_->cloudView();
  cloud->applyCameraPreset(CameraPreset::kBirdsEye);
  cloud->renderNow();
  // From above, the highest point of a small patch ahead of the car has nothing over it.
  int32_t target = -1;
  for (std::size_t i = 0; i < ref.scan.size(); ++i) {
    const LidarPoint& p = ref.scan.points[i];
    if (p.x > 8 && p.x < 12 && std::abs(p.y) < 3 &&
        (target < 0 || p.z > ref.scan.points[target].z)) {
      target = static_cast<int32_t>(i);
    }
  }
  ASSERT_GE(target, 0);
  const QPointF pos = cloud->widgetPositionOf(target);
  ASSERT_TRUE(cloud->rect().contains(pos.toPoint())) << pos.x() << "," << pos.y();
  QSignalSpy picked(cloud, &PointCloudView::pointPicked);
  sendMouse(cloud, QEvent::MouseButtonPress, pos, Qt::LeftButton, Qt::LeftButton);
  sendMouse(cloud, QEvent::MouseButtonRelease, pos, Qt::LeftButton, Qt::NoButton);
  ASSERT_EQ(picked.count(), 1);
  EXPECT_EQ(picked.front().front().toInt(), target);
  EXPECT_EQ(window_->selection()->selectedPoints(), std::vector<int32_t>{target});
  const int pixel = ref.image.pixelOfPoint(static_cast<std::size_t>(target));
  ASSERT_GE(pixel, 0);
  EXPECT_EQ(window_->rangeView()->selectedPixels(), std::vector<int>{pixel});
  EXPECT_EQ(cloud->selectedPointIds(), std::vector<int32_t>{target});
  EXPECT_TRUE(window_->studioStatusBar()->cursorText().startsWith(
      QString("selected point %1,").arg(target)))
      << window_->studioStatusBar()->cursorText().toStdString();
}

TEST_F(StudioWindowTest, HidingAClassRemovesItsPointsFromBothViews) {
  const Reference ref = reference();
  window_->classPanel()->setClassVisible(40, false);  // road
  const std::vector<int32_t> shown = window_->cloudView()->shownPointIds();
  std::size_t expected = 0;
  for (std::size_t i = 0; i < ref.scan.size(); ++i) expected += ref.labels.semantic(i) != 40;
  EXPECT_EQ(shown.size(), expected);
  for (int32_t i : shown) ASSERT_NE(ref.labels.semantic(i), 40u) << "point " << i;
  // A pixel holding only road points is drawn in the hidden colour.
  const QImage& image = window_->rangeView()->image();
  int road_only = 0;
  for (int p = 0; p < ref.image.pixelCount(); ++p) {
    if (ref.image.pointCountAt(p) == 0) continue;
    bool all_road = true;
    for (const int32_t* i = ref.image.pointsAtBegin(p); i != ref.image.pointsAtEnd(p); ++i) {
      all_road = all_road && ref.labels.semantic(*i) == 40;
    }
    if (!all_road) continue;
    ++road_only;
    ASSERT_EQ(pixelOf(image, p), (Rgb{40, 40, 40})) << "pixel " << p;
  }
  EXPECT_GT(road_only, 1000);

  window_->classPanel()->setGroundHidden(true);
  const std::set<uint32_t> ground = {40, 44, 48, 49, 60, 72};
  const std::vector<int32_t> without_ground = window_->cloudView()->shownPointIds();
  expected = 0;
  for (std::size_t i = 0; i < ref.scan.size(); ++i)
    expected += !ground.count(ref.labels.semantic(i));
  EXPECT_EQ(without_ground.size(), expected);

  window_->classPanel()->showAll();
  EXPECT_EQ(window_->cloudView()->shownPointIds().size(), ref.scan.size());
}

TEST_F(StudioWindowTest, ScreenshotContainsTheRenderedCloud) {
  const QImage shot = window_->screenshot();
  ASSERT_FALSE(shot.isNull());
  EXPECT_EQ(shot.size(), window_->size() * window_->devicePixelRatioF());
  // The 3D view's area holds more than its background: the points were rendered.
  PointCloudView* cloud = window_->cloudView();
  const QRect area(cloud->mapTo(window_.get(), QPoint(0, 0)), cloud->size());
  const QColor background = cloud->backgroundColour();
  int coloured = 0;
  for (int y = area.top(); y < area.bottom(); y += 4) {
    for (int x = area.left(); x < area.right(); x += 4) {
      coloured += shot.pixelColor(x, y) != background;
    }
  }
  EXPECT_GT(coloured, 500);
}

// A dataset in a temp folder: scan 0 is the real scan, scan 1 is truncated mid-record.
TEST(StudioWindowErrors, TruncatedScanIsReportedAndTheWindowStaysUsable) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const std::string velodyne = dir.file("sequences/00/velodyne");
  fs::create_directories(velodyne);
  const std::string bytes = test::readWholeFileForTest(test::sharedData(kScan0));
  test::writeRawFile(velodyne + "/000000.bin", bytes.data(), bytes.size());
  test::writeRawFile(velodyne + "/000001.bin", bytes.data(), 16 * 1000 + 7);
  // Scan 0's labels are one record short: the scan still shows, the problem is a warning.
  fs::create_directories(dir.file("sequences/00/labels"));
  const std::string labels = test::readWholeFileForTest(test::sharedData(kLabels0));
  test::writeRawFile(dir.file("sequences/00/labels/000000.label"), labels.data(),
                     labels.size() - 4);

  LpsStudioWindow window(test::studioSchema(),
                         StudioOptions().useSettings(false).errorDialogs(false));
  window.show();
  QSignalSpy shown(&window, &MainWindow::scanShown);
  QSignalSpy errors(window.errors(), &ErrorReporter::errorOccurred);
  ASSERT_TRUE(window.openPath(QString::fromStdString(dir.path())));
  EXPECT_TRUE(window.studioStatusBar()->isLoadingShown());  // decoding runs on the worker
  ASSERT_TRUE(test::waitForScan(window, shown, 0));
  EXPECT_FALSE(window.studioStatusBar()->isLoadingShown());
  EXPECT_EQ(window.colourMode(), ColourMode::kRange);  // no usable labels: the range colours
  EXPECT_TRUE(window.studioStatusBar()->warningText().contains("000000.label"))
      << window.studioStatusBar()->warningText().toStdString();

  window.showScan(1);
  if (errors.isEmpty()) {
    ASSERT_TRUE(errors.wait(30000));
  }
  ASSERT_EQ(errors.count(), 1);
  const QString file = errors.front().at(0).toString();
  const QString message = errors.front().at(1).toString();
  EXPECT_TRUE(file.endsWith("000001.bin")) << file.toStdString();
  EXPECT_TRUE(message.contains("000001.bin")) << message.toStdString();
  EXPECT_EQ(window.currentIndex(), 0);  // the last good scan stays on screen

  // Still usable: scan 0 shows again, hover works.
  window.showScan(0);
  ASSERT_TRUE(test::waitForScan(window, shown, 0));
  window.selection()->hoverPixel(window.currentScan()->image.pixelOfPoint(0));
  EXPECT_FALSE(window.cloudView()->highlightedPointIds().empty());

  // A path that does not exist is an error too, not a crash.
  EXPECT_FALSE(window.openPath(QString::fromStdString(dir.file("missing"))));
  EXPECT_EQ(errors.count(), 2);
  EXPECT_EQ(window.currentIndex(), 0);
}

TEST(StudioWindowErrors, ErrorDialogNamesTheFileAndDoesNotBlock) {
  LPS_REQUIRE_DISPLAY();
  LpsStudioWindow window(test::studioSchema(),
                         StudioOptions().useSettings(false).errorDialogs(true));
  window.show();
  test::TempDir dir;
  const QString missing = QString::fromStdString(dir.file("no-such-scan.bin"));
  EXPECT_FALSE(window.openPath(missing));  // returns at once: the dialog is not modal
  QMessageBox* dialog = window.findChild<QMessageBox*>();
  ASSERT_NE(dialog, nullptr);
  EXPECT_TRUE(dialog->isVisible());
  EXPECT_FALSE(dialog->isModal());
  EXPECT_TRUE(dialog->text().contains(missing)) << dialog->text().toStdString();
  EXPECT_TRUE(dialog->informativeText().contains("no-such-scan.bin"));
  // A second error reuses the dialog instead of stacking windows.
  EXPECT_FALSE(window.openPath(missing + "2"));
  EXPECT_EQ(window.findChildren<QMessageBox*>().size(), 1);
  dialog->close();
}

TEST(StudioWindowSettings, RecentDatasetsAndViewSettingsComeBack) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                     QString::fromStdString(dir.path()));
  const QString dataset = QString::fromStdString(test::sharedData("semantickitti"));
  {
    LpsStudioWindow window(test::studioSchema(), StudioOptions().errorDialogs(false));
    window.show();
    QSignalSpy shown(&window, &MainWindow::scanShown);
    ASSERT_TRUE(window.openPath(dataset));
    ASSERT_TRUE(test::waitForScan(window, shown, 0));
    window.rangeView()->setRowStretch(7);
    window.cloudView()->setPointSize(4.0);
    window.close();
  }
  LpsStudioWindow again(test::studioSchema(), StudioOptions().errorDialogs(false));
  EXPECT_EQ(again.rangeView()->rowStretch(), 7);
  EXPECT_EQ(again.cloudView()->pointSize(), 4.0);
  QMenu* recent = again.findChild<QMenu*>("RecentMenu");
  ASSERT_NE(recent, nullptr);
  ASSERT_FALSE(recent->actions().isEmpty());
  EXPECT_EQ(recent->actions().front()->text(), QFileInfo(dataset).absoluteFilePath());
}

TEST(StudioWindowSingleScan, OpensOneScanFileWithItsSiblingLabels) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  LpsStudioWindow window(test::studioSchema(),
                         StudioOptions().useSettings(false).errorDialogs(false));
  window.show();
  QSignalSpy shown(&window, &MainWindow::scanShown);
  ASSERT_TRUE(window.openPath(QString::fromStdString(test::sharedData(kScan0))));
  ASSERT_TRUE(test::waitForScan(window, shown, 0));
  EXPECT_EQ(window.navigator()->scanCount(), 1);
  ASSERT_TRUE(window.currentScan()->hasLabels());
  EXPECT_EQ(window.colourMode(), ColourMode::kSemantic);
}

// A nuScenes keyframe opens like a KITTI scan, its range image built from the 32 rings.
TEST(StudioWindowSingleScan, OpensANuScenesKeyframeWithThirtyTwoRows) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  LpsStudioWindow window(test::studioSchema(),
                         StudioOptions().useSettings(false).errorDialogs(false));
  window.show();
  QSignalSpy shown(&window, &MainWindow::scanShown);
  ASSERT_TRUE(window.openPath(QString::fromStdString(
      test::sharedData("nuscenes/samples/LIDAR_TOP/"
                       "n008-2018-08-30-10-33-52-0400__LIDAR_TOP__1535639716699138.pcd.bin"))));
  ASSERT_TRUE(test::waitForScan(window, shown, 0));
  ASSERT_NE(window.currentScan(), nullptr);
  EXPECT_EQ(window.currentScan()->scan.size(), 34400u);
  EXPECT_EQ(window.currentScan()->image.height(), 32);
}

}  // namespace
}  // namespace lps

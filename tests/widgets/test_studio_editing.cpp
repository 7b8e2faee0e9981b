// Annotation editing in the lps-studio window, with real widgets, real mouse and key events and
// a real VTK render window (run under xvfb-run). The expected point sets come from the range
// image geometry and VTK's own world-to-display mapping, not from the editing code.

#include <gtest/gtest.h>
#include <signal.h>

#include <QApplication>
#include <QEventLoop>
#include <QMouseEvent>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QWheelEvent>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/classes/ClassPanelDock.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/cloudview/ToolOutlineOverlay.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/EditFilterDock.h"
#include "widgets/editing/InstancePanelDock.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/window/ErrorReporter.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

const char* kScan0 = "semantickitti/sequences/00/velodyne/000000.bin";
const char* kLabels0 = "semantickitti/sequences/00/labels/000000.label";

void sendMouse(QWidget* widget, QEvent::Type type, QPointF pos, Qt::MouseButton button,
               Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QMouseEvent event(type, pos, widget->mapToGlobal(pos.toPoint()), button, buttons, modifiers);
  QApplication::sendEvent(widget, &event);
}

// A dataset in `dir` holding a copy of the real scan 0 and its labels.
void copyRealScan(const test::TempDir& dir) {
  fs::create_directories(dir.file("sequences/00/velodyne"));
  fs::create_directories(dir.file("sequences/00/labels"));
  fs::copy_file(test::sharedData(kScan0), dir.file("sequences/00/velodyne/000000.bin"));
  fs::copy_file(test::sharedData(kLabels0), dir.file("sequences/00/labels/000000.label"));
}

std::unique_ptr<MainWindow> openWindow(const std::string& dataset, StudioOptions options) {
  auto window = std::make_unique<LpsStudioWindow>(test::studioSchema(),
                                                  options.useSettings(false).errorDialogs(false));
  window->resize(1400, 900);
  window->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  QApplication::setActiveWindow(window.get());
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  EXPECT_TRUE(window->openPath(QString::fromStdString(dataset)));
  EXPECT_TRUE(test::waitForScan(*window, shown, 0));
  return window;
}

PanopticLabels readLabels(const std::string& path, std::size_t n) {
  Result<PanopticLabels> labels = readLabelFile(path, n);
  EXPECT_TRUE(labels.isOk()) << (labels ? "" : labels.message());
  return labels ? labels.value() : PanopticLabels();
}

// A rectangle drawn with the lasso tool in the range image; returns its outline in image
// coordinates as the view mapped it.
std::vector<QPointF> drawLasso(RangeImageView* view, QPointF a, QPointF b,
                               Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  const std::vector<QPointF> corners = {a, QPointF(b.x(), a.y()), b, QPointF(a.x(), b.y())};
  std::vector<QPointF> image;
  sendMouse(view, QEvent::MouseButtonPress, corners[0], Qt::LeftButton, Qt::LeftButton, modifiers);
  for (const QPointF& c : corners) {
    image.push_back(view->imagePosition(c));
    if (&c != &corners[0]) sendMouse(view, QEvent::MouseMove, c, Qt::NoButton, Qt::LeftButton);
  }
  sendMouse(view, QEvent::MouseButtonRelease, corners.back(), Qt::LeftButton, Qt::NoButton,
            modifiers);
  return image;
}

TEST(StudioEditing, LassoInTheRangeImageThenSaveWritesExactlyThosePoints) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  copyRealScan(dir);
  auto window = openWindow(dir.path(), StudioOptions());
  const std::string label_path = dir.file("sequences/00/labels/000000.label");
  Result<Scan> scan = readPointCloud(dir.file("sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan.isOk());
  const PanopticLabels original = readLabels(label_path, scan->size());
  const RangeImage image = projectScan(scan.value(), ProjectionConfig()).image;

  // Ctrl+Shift+3 picks palette class 13 (building), key 2 the polygon tool.
  QTest::keyClick(window.get(), Qt::Key_3, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(window->session()->palette()->currentClass(), 50u);
  QTest::keyClick(window.get(), Qt::Key_2);
  ASSERT_EQ(window->session()->editTool(), MainWindow::EditTool::kPolygon);
  RangeImageView* view = window->rangeView();
  view->setZoom(4.0, view->pixelCentre(image.pixelIndex(30, 1000)));
  const QPointF a = view->pixelCentre(image.pixelIndex(26, 990)) + QPointF(0.3, 0.3);
  const QPointF b = view->pixelCentre(image.pixelIndex(38, 1030)) + QPointF(0.3, 0.3);
  const std::vector<QPointF> outline = drawLasso(view, a, b);

  // Expected: the closest point of every occupied pixel whose centre lies inside the rectangle.
  std::set<uint32_t> expected;
  const double x0 = outline[0].x(), y0 = outline[0].y(), x1 = outline[2].x(), y1 = outline[2].y();
  for (int p = 0; p < image.pixelCount(); ++p) {
    const double cx = p % image.width() + 0.5, cy = p / image.width() + 0.5;
    if (cx > x0 && cx < x1 && cy > y0 && cy < y1 && image.pointCountAt(p) > 0) {
      expected.insert(static_cast<uint32_t>(image.closestPoint(p)));
    }
  }
  ASSERT_GT(expected.size(), 100u);
  const AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  EXPECT_TRUE(doc->isDirty());
  EXPECT_TRUE(window->undoAction()->isEnabled());
  EXPECT_TRUE(window->undoAction()->text().startsWith("&Undo "))
      << window->undoAction()->text().toStdString();

  // Undo and redo through the keys.
  const PanopticLabels edited = doc->labels();
  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(doc->labels().values(), original.values());
  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(doc->labels().values(), edited.values());
  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
  QTest::keyClick(window.get(), Qt::Key_Y, Qt::ControlModifier);
  EXPECT_EQ(doc->labels().values(), edited.values());

  // The range image shows the new class at an edited pixel, without a full redraw.
  const int shown_pixel = image.pixelOfPoint(*expected.begin());
  const QColor c =
      view->image().pixelColor(shown_pixel % image.width(), shown_pixel / image.width());
  const Rgb building = test::studioSchema().rawColour(50);
  EXPECT_EQ((Rgb{uint8_t(c.red()), uint8_t(c.green()), uint8_t(c.blue())}), building);

  QTest::keyClick(window.get(), Qt::Key_S, Qt::ControlModifier);
  EXPECT_FALSE(doc->isDirty());
  EXPECT_TRUE(fs::exists(label_path + ".bak"));
  const PanopticLabels saved = readLabels(label_path, scan->size());
  for (std::size_t i = 0; i < saved.size(); ++i) {
    if (expected.count(static_cast<uint32_t>(i))) {
      ASSERT_EQ(saved.raw(i), 50u) << "point " << i;
    } else {
      ASSERT_EQ(saved.raw(i), original.raw(i)) << "point " << i;
    }
  }
}

// A wall of points 10 m ahead and a second wall 15 m ahead on the same lines of sight.
std::vector<LidarPoint> twoWalls(std::size_t& front_count) {
  std::vector<LidarPoint> points;
  for (int pass = 0; pass < 2; ++pass) {
    const float depth = pass == 0 ? 10.f : 15.f;
    for (int a = -10; a <= 10; ++a) {
      for (int b = -10; b <= 10; ++b) {
        const float s = depth / 10.f;
        points.push_back({depth, a * 0.1f * s, b * 0.1f * s, 0.5f});
      }
    }
    if (pass == 0) front_count = points.size();
  }
  return points;
}

// The two-walls scan in a window whose 3D camera sits at the origin looking down +x, so the
// front wall hides the back one.
struct TwoWallsWindow {
  test::TempDir dir;
  std::size_t front = 0;
  std::vector<LidarPoint> points;
  std::unique_ptr<MainWindow> window;
  PointCloudView* cloud = nullptr;
};

std::unique_ptr<TwoWallsWindow> openTwoWallsWindow() {
  auto w = std::make_unique<TwoWallsWindow>();
  fs::create_directories(w->dir.file("sequences/00/velodyne"));
  w->points = twoWalls(w->front);
  test::writeKittiBin(w->dir.file("sequences/00/velodyne/000000.bin"), w->points);
  w->window = openWindow(w->dir.path(), StudioOptions());
  w->cloud = w->window->cloudView();
  w->cloud->setPointSize(4.0);
  CameraPose pose;
  pose.position = {0, 0, 0};
  pose.focal_point = {1, 0, 0};
  pose.view_up = {0, 0, 1};
  w->cloud->setCamera(pose);
  w->cloud->renderNow();
  return w;
}

TEST(StudioEditing, BrushIn3DVisibleOnlySparesOccludedPointsAndThroughModeReachesThem) {
  LPS_REQUIRE_DISPLAY();
  auto walls = openTwoWallsWindow();
  const std::size_t front = walls->front;
  const std::vector<LidarPoint>& points = walls->points;
  auto& window = walls->window;
  PointCloudView* cloud = walls->cloud;

  QTest::keyClick(window.get(), Qt::Key_1);
  ASSERT_EQ(window->session()->editTool(), MainWindow::EditTool::kBrush);
  window->session()->palette()->setCurrentClass(10);  // car
  window->session()->setBrushRadius(10.f);            // 40 screen pixels in 3D
  ASSERT_TRUE(window->session()->visibleOnly());
  const int32_t centre = static_cast<int32_t>(10 * 21 + 10);  // the front wall's middle point
  const QPointF pos = cloud->widgetPositionOf(centre);
  ASSERT_TRUE(cloud->rect().contains(pos.toPoint()));
  sendMouse(cloud, QEvent::MouseButtonPress, pos, Qt::LeftButton, Qt::LeftButton);
  sendMouse(cloud, QEvent::MouseButtonRelease, pos, Qt::LeftButton, Qt::NoButton);

  const AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  const float radius = 40.f;
  int front_hit = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const QPointF at = cloud->widgetPositionOf(static_cast<int32_t>(i));
    const double d = std::hypot(at.x() - pos.x(), at.y() - pos.y());
    const uint32_t label = doc->labels().semantic(i);
    if (i >= front) {
      ASSERT_EQ(label, 0u) << "occluded point " << i << " was painted";
    } else if (d < radius - 1.0) {
      ASSERT_EQ(label, 10u) << "visible point " << i << " under the brush";
      ++front_hit;
    } else if (d > radius + 1.0) {
      ASSERT_EQ(label, 0u) << "point " << i << " outside the brush";
    }
  }
  EXPECT_GT(front_hit, 20);

  // Through mode (V) reaches the wall behind: the same stroke now paints its points too.
  QTest::keyClick(window.get(), Qt::Key_V);
  ASSERT_FALSE(window->session()->visibleOnly());
  window->session()->palette()->setCurrentClass(50);
  sendMouse(cloud, QEvent::MouseButtonPress, pos, Qt::LeftButton, Qt::LeftButton);
  sendMouse(cloud, QEvent::MouseButtonRelease, pos, Qt::LeftButton, Qt::NoButton);
  int back_hit = 0;
  for (std::size_t i = front; i < points.size(); ++i) back_hit += doc->labels().semantic(i) == 50;
  EXPECT_GT(back_hit, 20);
  // One brush stroke is one undo step.
  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
  for (std::size_t i = front; i < points.size(); ++i) ASSERT_EQ(doc->labels().semantic(i), 0u);
}

TEST(StudioEditing, BoxAndLassoIn3DSelectWhatTheRectangleCovers) {
  LPS_REQUIRE_DISPLAY();
  auto walls = openTwoWallsWindow();
  const std::size_t front = walls->front;
  const std::vector<LidarPoint>& points = walls->points;
  auto& window = walls->window;
  PointCloudView* cloud = walls->cloud;
  const AnnotationDocument* doc = window->editing()->document();
  QTest::keyClick(window.get(), Qt::Key_3);
  ASSERT_EQ(window->session()->editTool(), MainWindow::EditTool::kBox);
  window->session()->palette()->setCurrentClass(50);
  // A rectangle over a quarter of the walls, in VTK's display mapping.
  const QPointF centre = cloud->widgetPositionOf(10 * 21 + 10);
  const QPointF corner = cloud->widgetPositionOf(20 * 21 + 20);
  const QRectF box = QRectF(centre + QPointF(3, -3), corner + QPointF(5, -5)).normalized();
  auto expectInside = [&](uint32_t label, bool front_only) {
    int inside = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const QPointF at = cloud->widgetPositionOf(static_cast<int32_t>(i));
      const bool in = box.adjusted(1, 1, -1, -1).contains(at);
      const bool out = !box.adjusted(-1, -1, 1, 1).contains(at);
      const bool reachable = !front_only || i < front;
      if (in && reachable) {
        ASSERT_EQ(doc->labels().semantic(i), label) << "point " << i;
        ++inside;
      } else if (out || !reachable) {
        ASSERT_NE(doc->labels().semantic(i), label) << "point " << i;
      }
    }
    EXPECT_GT(inside, 30);
  };
  sendMouse(cloud, QEvent::MouseButtonPress, box.topLeft(), Qt::LeftButton, Qt::LeftButton);
  sendMouse(cloud, QEvent::MouseMove, box.center(), Qt::NoButton, Qt::LeftButton);
  sendMouse(cloud, QEvent::MouseButtonRelease, box.bottomRight(), Qt::LeftButton, Qt::NoButton);
  expectInside(50, true);  // visible only: the front wall

  // The same outline as a lasso in through mode reaches both walls.
  QTest::keyClick(window.get(), Qt::Key_V);
  QTest::keyClick(window.get(), Qt::Key_2);
  window->session()->palette()->setCurrentClass(70);
  ASSERT_EQ(cloud->widgetPositionOf(10 * 21 + 10), centre);  // the view did not move
  const std::vector<QPointF> outline = {box.topLeft(), box.topRight(), box.bottomRight(),
                                        box.bottomLeft()};
  sendMouse(cloud, QEvent::MouseButtonPress, outline[0], Qt::LeftButton, Qt::LeftButton);
  for (std::size_t k = 1; k < outline.size(); ++k) {
    sendMouse(cloud, QEvent::MouseMove, outline[k], Qt::NoButton, Qt::LeftButton);
  }
  sendMouse(cloud, QEvent::MouseButtonRelease, outline.back(), Qt::LeftButton, Qt::NoButton);
  expectInside(70, false);
}

// Whether the rendered 3D view shows the outline's white near widget position `at`.
bool outlineDrawnNear(PointCloudView* cloud, QPointF at) {
  cloud->renderNow();
  const QImage frame = cloud->grabFramebuffer();
  const double ratio = cloud->devicePixelRatioOfView();
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      const QPoint p(static_cast<int>(at.x() * ratio) + dx, static_cast<int>(at.y() * ratio) + dy);
      if (frame.valid(p) && frame.pixelColor(p) == QColor(255, 255, 255)) return true;
    }
  }
  return false;
}

TEST(StudioEditing, ThreeDToolsDrawTheirOutlineWhileDragging) {
  LPS_REQUIRE_DISPLAY();
  auto walls = openTwoWallsWindow();
  auto& window = walls->window;
  PointCloudView* cloud = walls->cloud;
  const ToolOutlineOverlay& outline = cloud->toolOutline();
  const QPointF centre = cloud->widgetPositionOf(10 * 21 + 10);
  const QPointF corner = cloud->widgetPositionOf(20 * 21 + 20);

  // Box: the rectangle from the press to the cursor, gone at release.
  QTest::keyClick(window.get(), Qt::Key_3);
  EXPECT_FALSE(outline.visible());
  sendMouse(cloud, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
  sendMouse(cloud, QEvent::MouseMove, corner, Qt::NoButton, Qt::LeftButton);
  ASSERT_TRUE(outline.visible());
  const QRectF box = QRectF(centre, corner).normalized();
  ASSERT_EQ(outline.vertices().size(), 5u);
  for (const QPointF& v : outline.vertices()) {
    EXPECT_TRUE(std::abs(v.x() - box.left()) < 1e-9 || std::abs(v.x() - box.right()) < 1e-9);
    EXPECT_TRUE(std::abs(v.y() - box.top()) < 1e-9 || std::abs(v.y() - box.bottom()) < 1e-9);
  }
  const QPointF top_middle((box.left() + box.right()) / 2, box.top());
  EXPECT_TRUE(outlineDrawnNear(cloud, top_middle));
  sendMouse(cloud, QEvent::MouseButtonRelease, corner, Qt::LeftButton, Qt::NoButton);
  EXPECT_FALSE(outline.visible());
  EXPECT_FALSE(outlineDrawnNear(cloud, top_middle));

  // Lasso: the polygon so far, closed back to its first vertex.
  QTest::keyClick(window.get(), Qt::Key_2);
  sendMouse(cloud, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
  sendMouse(cloud, QEvent::MouseMove, QPointF(corner.x(), centre.y()), Qt::NoButton,
            Qt::LeftButton);
  sendMouse(cloud, QEvent::MouseMove, corner, Qt::NoButton, Qt::LeftButton);
  ASSERT_EQ(outline.vertices().size(), 4u);
  EXPECT_EQ(outline.vertices().front(), outline.vertices().back());
  EXPECT_NEAR(outline.vertices()[2].x(), corner.x(), 1e-3);  // the lasso keeps floats
  EXPECT_NEAR(outline.vertices()[2].y(), corner.y(), 1e-3);
  sendMouse(cloud, QEvent::MouseButtonRelease, corner, Qt::LeftButton, Qt::NoButton);
  EXPECT_FALSE(outline.visible());

  // Brush: a circle of the 3D brush radius (4 screen pixels per range-image pixel) around the
  // hovering cursor, following the [ and ] keys.
  QTest::keyClick(window.get(), Qt::Key_1);
  window->session()->setBrushRadius(10.f);
  sendMouse(cloud, QEvent::MouseMove, centre, Qt::NoButton, Qt::NoButton);
  ASSERT_TRUE(outline.visible());
  auto radius = [&] {
    const QPointF v = outline.vertices().front() - centre;
    return std::hypot(v.x(), v.y());
  };
  EXPECT_NEAR(radius(), 40.0, 1e-9);
  EXPECT_TRUE(outlineDrawnNear(cloud, centre + QPointF(40, 0)));
  QTest::keyClick(window.get(), Qt::Key_BracketLeft);
  EXPECT_NEAR(radius(), 36.0, 1e-9);
  QTest::keyClick(window.get(), Qt::Key_0);  // navigate: no outline
  EXPECT_FALSE(outline.visible());
}

TEST(StudioEditing, SavingWhereTheLabelsFolderIsAFileReportsAndKeepsTheEdits) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  fs::create_directories(dir.file("sequences/00/velodyne"));
  fs::copy_file(test::sharedData(kScan0), dir.file("sequences/00/velodyne/000000.bin"));
  // labels/ is a regular file: no save can create a file under it (even as root).
  test::writeRawFile(dir.file("sequences/00/labels"), "x", 1);
  auto window = openWindow(dir.path(), StudioOptions());
  QSignalSpy errors(window->errors(), &ErrorReporter::errorOccurred);
  AnnotationController* editing = window->editing();
  ASSERT_TRUE(editing->hasDocument());
  window->session()->palette()->setCurrentClass(40);
  editing->applyToPoints(StrokeMode::kAssignClass, {1, 2, 3, 500});
  const PanopticLabels edited = editing->document()->labels();
  QTest::keyClick(window.get(), Qt::Key_S, Qt::ControlModifier);
  ASSERT_EQ(errors.count(), 1);
  EXPECT_TRUE(errors.front().at(0).toString().endsWith("000000.label"));
  EXPECT_TRUE(editing->isDirty());
  EXPECT_EQ(editing->document()->labels().values(), edited.values());
  // Save As to another dataset folder works and writes the edits.
  ASSERT_TRUE(window->session()->saveLabelsToDataset(QString::fromStdString(dir.file("out"))));
  const PanopticLabels saved =
      readLabels(dir.file("out/sequences/00/labels/000000.label"), edited.size());
  EXPECT_EQ(saved.values(), edited.values());
  EXPECT_FALSE(editing->isDirty());
}

TEST(StudioEditing, ExportWritesTheSavedScansInSemanticKittiLayout) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  copyRealScan(dir);
  auto window = openWindow(dir.path(), StudioOptions());
  window->session()->palette()->setCurrentClass(30);
  window->editing()->applyToPoints(StrokeMode::kNewInstance, {100, 101, 102});
  ASSERT_TRUE(window->session()->saveLabels());
  QSignalSpy finished(window->session(), &EditingSession::exportFinished);
  ASSERT_TRUE(window->session()->exportEditedScans(QString::fromStdString(dir.file("export"))));
  ASSERT_TRUE(finished.wait(30000));
  EXPECT_TRUE(finished.front().at(0).toBool()) << finished.front().at(1).toString().toStdString();
  const std::string out = dir.file("export/sequences/00");
  EXPECT_EQ(test::readWholeFileForTest(out + "/velodyne/000000.bin"),
            test::readWholeFileForTest(test::sharedData(kScan0)));
  const PanopticLabels exported =
      readLabels(out + "/labels/000000.label", window->editing()->document()->size());
  EXPECT_EQ(exported.values(), window->editing()->document()->labels().values());
  EXPECT_EQ(exported.semantic(101), 30u);
  EXPECT_GT(exported.instance(101), 0u);
  // The instance panel lists the new person instance (it refreshes on a short timer after edits,
  // which the export may outrun: wait for that refresh).
  InstancePanelDock* panel = window->session()->instancePanel();
  auto listed = [&] {
    for (int r = 0; r < panel->rowCount(); ++r) {
      if (panel->instanceAt(r).semantic == 30 &&
          panel->instanceAt(r).id == exported.instance(101) && panel->cellText(r, 2) == "3") {
        return true;
      }
    }
    return false;
  };
  ASSERT_TRUE(test::waitForEditingPanels(*window));
  EXPECT_TRUE(listed());
}

TEST(StudioEditing, FiltersKeepToolsOffHiddenPointsAndHiddenOptionReachesBehindPixels) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  copyRealScan(dir);
  auto window = openWindow(dir.path(), StudioOptions());
  Result<Scan> scan = readPointCloud(dir.file("sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan.isOk());
  const PanopticLabels original =
      readLabels(dir.file("sequences/00/labels/000000.label"), scan->size());
  const RangeImage image = projectScan(scan.value(), ProjectionConfig()).image;

  window->classPanel()->setClassVisible(40, false);  // road: hidden, so untouchable
  QTest::keyClick(window.get(), Qt::Key_H);          // hidden points behind a pixel too
  ASSERT_TRUE(window->session()->includeHidden());
  QTest::keyClick(window.get(), Qt::Key_4, Qt::ControlModifier | Qt::ShiftModifier);  // fence
  ASSERT_EQ(window->session()->palette()->currentClass(), 51u);
  QTest::keyClick(window.get(), Qt::Key_2);
  // A 12 x 40 pixel window where road and other classes meet (most of both).
  int best = -1, top = 0, left = 0;
  for (int r0 = 30; r0 + 12 <= image.height(); r0 += 4) {
    for (int c0 = 0; c0 + 40 <= image.width(); c0 += 40) {
      int road = 0, other = 0;
      for (int r = r0; r < r0 + 12; ++r) {
        for (int col = c0; col < c0 + 40; ++col) {
          const int p = image.pixelIndex(r, col);
          for (const int32_t* i = image.pointsAtBegin(p); i != image.pointsAtEnd(p); ++i) {
            (original.semantic(*i) == 40 ? road : other) += original.semantic(*i) != 0;
          }
        }
      }
      if (std::min(road, other) > best) best = std::min(road, other), top = r0, left = c0;
    }
  }
  RangeImageView* view = window->rangeView();
  view->setZoom(4.0, view->pixelCentre(image.pixelIndex(top + 6, left + 20)));
  const QPointF a = view->pixelCentre(image.pixelIndex(top, left)) + QPointF(0.2, 0.2);
  const QPointF b = view->pixelCentre(image.pixelIndex(top + 11, left + 39)) + QPointF(0.2, 0.2);
  const std::vector<QPointF> outline = drawLasso(view, a, b);

  // Expected, pixel by pixel: the first non-road point, then the non-road points up to 0.5 m
  // behind it (the default tolerance).
  std::set<uint32_t> expected;
  int road_pixels = 0, behind = 0;
  const double x0 = outline[0].x(), y0 = outline[0].y(), x1 = outline[2].x(), y1 = outline[2].y();
  for (int p = 0; p < image.pixelCount(); ++p) {
    const double cx = p % image.width() + 0.5, cy = p / image.width() + 0.5;
    if (!(cx > x0 && cx < x1 && cy > y0 && cy < y1)) continue;
    float front = -1.f;
    for (const int32_t* i = image.pointsAtBegin(p); i != image.pointsAtEnd(p); ++i) {
      if (original.semantic(*i) == 40) {
        road_pixels += i == image.pointsAtBegin(p);
        continue;
      }
      const float range = scan->points[*i].range();
      if (front < 0.f) {
        front = range;
      } else if (range - front <= 0.5f) {
        ++behind;  // reached only because hidden points are included
      }
      if (range - front <= 0.5f) expected.insert(static_cast<uint32_t>(*i));
    }
  }
  ASSERT_GT(road_pixels, 20) << "the lasso should cover road";
  ASSERT_GT(behind, 0) << "the lasso should cover pixels with points hidden behind";
  ASSERT_GT(expected.size(), 20u);
  const PanopticLabels& now = window->editing()->document()->labels();
  for (std::size_t i = 0; i < now.size(); ++i) {
    if (original.semantic(i) == 40) {
      ASSERT_EQ(now.raw(i), original.raw(i)) << "road point " << i;
    }
    ASSERT_EQ(now.raw(i), expected.count(uint32_t(i)) ? 51u : original.raw(i)) << "point " << i;
  }

  // The height filter hides the points below it from the 3D view (and so from the tools).
  window->session()->editFilters()->setFilters(
      EditFilters().hideBelowHeight(true).groundHeightM(-1.0f));
  for (int32_t i : window->cloudView()->shownPointIds()) {
    ASSERT_GE(scan->points[i].z, -1.0f);
    ASSERT_NE(now.semantic(i), 40u);
  }
}

TEST(StudioEditing, RegionFillClickFollowsRangeContinuity) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  copyRealScan(dir);
  auto window = openWindow(dir.path(), StudioOptions());
  Result<Scan> scan = readPointCloud(dir.file("sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan.isOk());
  const RangeImage image = projectScan(scan.value(), ProjectionConfig()).image;
  const PanopticLabels original =
      readLabels(dir.file("sequences/00/labels/000000.label"), scan->size());
  // Seed: an occupied pixel in the middle rows.
  int seed = image.pixelIndex(20, 700);
  while (image.pointCountAt(seed) == 0) ++seed;
  // Brute-force fixed point: a pixel joins when a 4-neighbour (columns wrap) in the region has
  // a range within 0.3 m.
  std::vector<uint8_t> in(image.pixelCount(), 0);
  in[seed] = 1;
  for (bool grew = true; grew;) {
    grew = false;
    for (int p = 0; p < image.pixelCount(); ++p) {
      if (in[p] || image.pointCountAt(p) == 0) continue;
      const int r = p / image.width(), col = p % image.width();
      const int neighbours[4] = {r > 0 ? p - image.width() : -1,
                                 r + 1 < image.height() ? p + image.width() : -1,
                                 r * image.width() + (col + image.width() - 1) % image.width(),
                                 r * image.width() + (col + 1) % image.width()};
      for (int q : neighbours) {
        if (q >= 0 && in[q] && std::abs(image.range(q) - image.range(p)) <= 0.3f) {
          in[p] = 1;
          grew = true;
          break;
        }
      }
    }
  }
  QTest::keyClick(window.get(), Qt::Key_4);
  ASSERT_EQ(window->session()->editTool(), MainWindow::EditTool::kFill);
  window->session()->palette()->setCurrentClass(51);  // fence
  RangeImageView* view = window->rangeView();
  view->setZoom(4.0, view->pixelCentre(seed));
  sendMouse(view, QEvent::MouseButtonPress, view->pixelCentre(seed), Qt::LeftButton,
            Qt::LeftButton);
  sendMouse(view, QEvent::MouseButtonRelease, view->pixelCentre(seed), Qt::LeftButton,
            Qt::NoButton);
  const PanopticLabels& now = window->editing()->document()->labels();
  int filled = 0;
  for (int p = 0; p < image.pixelCount(); ++p) {
    if (image.pointCountAt(p) == 0) continue;
    const uint32_t closest = static_cast<uint32_t>(image.closestPoint(p));
    ASSERT_EQ(now.raw(closest), in[p] ? 51u : original.raw(closest)) << "pixel " << p;
    filled += in[p];
  }
  EXPECT_GT(filled, 1);
}

TEST(StudioEditing, PaletteKeysBrushRadiusKeysAndTheKeyMap) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  copyRealScan(dir);
  auto window = openWindow(dir.path(), StudioOptions());
  ClassPaletteDock* palette = window->session()->palette();
  QTest::keyClick(window.get(), Qt::Key_0, Qt::ShiftModifier);
  EXPECT_EQ(palette->currentClass(), 44u);                           // learning class 10: parking
  QTest::keyClick(window.get(), Qt::Key_Exclam, Qt::ShiftModifier);  // Shift+1 on a US keyboard
  EXPECT_EQ(palette->currentClass(), 10u);
  EXPECT_EQ(palette->currentText(), "car");
  EXPECT_EQ(window->editing()->currentClass(), 10u);
  QTest::keyClick(window.get(), Qt::Key_9, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(palette->currentClass(), 81u);  // learning class 19: traffic-sign
  QTest::keyClick(window.get(), Qt::Key_0, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(palette->currentClass(), 0u);
  EXPECT_EQ(palette->entries().size(), 20u);

  const float radius = window->session()->brushRadius();
  QTest::keyClick(window.get(), Qt::Key_BracketRight);
  EXPECT_EQ(window->session()->brushRadius(), radius + 1);
  QTest::keyClick(window.get(), Qt::Key_BracketLeft);
  QTest::keyClick(window.get(), Qt::Key_BracketLeft);
  EXPECT_EQ(window->session()->brushRadius(), radius - 1);
  QTest::keyClick(window.get(), Qt::Key_1);
  QWheelEvent wheel(QPointF(50, 20), window->rangeView()->mapToGlobal(QPoint(50, 20)), QPoint(),
                    QPoint(0, 240), Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(window->rangeView(), &wheel);
  EXPECT_EQ(window->session()->brushRadius(), radius + 1);
  EXPECT_EQ(window->rangeView()->zoom(), 1.0);  // Ctrl+wheel with a tool sizes the brush only
  for (const char* key : {"1: brush", "2: polygon", "Ctrl+Z", "Ctrl+Shift+Z", "Ctrl+S", "Left"}) {
    EXPECT_TRUE(window->keyMapText().contains(key)) << key;
  }
}

std::set<uint32_t> idsOf(const PanopticLabels& labels, const std::vector<uint32_t>& points) {
  std::set<uint32_t> ids;
  for (uint32_t p : points) ids.insert(labels.instance(p));
  return ids;
}

TEST(StudioEditing, InstancePanelMergesSplitsFramesAndDeletes) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  copyRealScan(dir);
  auto window = openWindow(dir.path(), StudioOptions());
  AnnotationController* editing = window->editing();
  const AnnotationDocument* doc = editing->document();
  window->session()->palette()->setCurrentClass(30);  // person
  QTest::keyClick(window.get(), Qt::Key_2);
  RangeImageView* view = window->rangeView();
  const int w = view->imageWidth();
  // Two Shift+lassos far apart (columns 300 and 1500): two new person instances.
  std::vector<std::vector<uint32_t>> parts;
  for (int col : {300, 1500}) {
    view->resetView();
    view->setZoom(4.0, view->pixelCentre(22 * w + col));
    const std::vector<uint32_t> before = doc->labels().values();
    drawLasso(view, view->pixelCentre(20 * w + col), view->pixelCentre(26 * w + col + 12),
              Qt::ShiftModifier);
    std::vector<uint32_t> changed;
    for (uint32_t i = 0; i < doc->size(); ++i) {
      if (doc->labels().raw(i) != before[i]) changed.push_back(i);
    }
    ASSERT_GT(changed.size(), 20u);
    ASSERT_EQ(idsOf(doc->labels(), changed).size(), 1u);
    parts.push_back(changed);
  }
  const InstanceRef first{30, doc->labels().instance(parts[0][0])};
  const InstanceRef second{30, doc->labels().instance(parts[1][0])};
  ASSERT_NE(first.id, second.id);
  ASSERT_TRUE(test::waitForEditingPanels(*window));  // the panel refreshes after the stroke
  InstancePanelDock* panel = window->session()->instancePanel();
  auto button = [&](const QString& text) {
    for (QPushButton* b : panel->findChildren<QPushButton*>()) {
      if (b->text() == text) return b;
    }
    return static_cast<QPushButton*>(nullptr);
  };
  auto rowOf = [&](const InstanceRef& ref) {
    for (int r = 0; r < panel->rowCount(); ++r) {
      if (panel->instanceAt(r) == ref) return r;
    }
    return -1;
  };
  ASSERT_GE(rowOf(first), 0);
  EXPECT_EQ(panel->cellText(rowOf(first), 2), QString::number(parts[0].size()));
  EXPECT_EQ(panel->cellText(rowOf(first), 3), "manual");

  panel->selectInstances({first, second});
  ASSERT_NE(button("Merge"), nullptr);
  QTest::mouseClick(button("Merge"), Qt::LeftButton);
  EXPECT_EQ(idsOf(doc->labels(), parts[0]), (std::set<uint32_t>{first.id}));
  EXPECT_EQ(idsOf(doc->labels(), parts[1]), (std::set<uint32_t>{first.id}));
  EXPECT_EQ(rowOf(second), -1);

  // Split by gaps: the two far-apart regions never share an id again.
  panel->selectInstances({first});
  QTest::mouseClick(button("Split (gap)"), Qt::LeftButton);
  const std::set<uint32_t> a = idsOf(doc->labels(), parts[0]), b = idsOf(doc->labels(), parts[1]);
  for (uint32_t id : a) EXPECT_EQ(b.count(id), 0u) << "id " << id << " spans both regions";

  // Frame: the camera looks at the centre of the instance's bounding box.
  const InstanceRef part_b{30, *b.begin()};
  panel->selectInstances({part_b});
  QTest::mouseClick(button("Frame"), Qt::LeftButton);
  double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
  for (uint32_t p : instanceMembers(doc->labels(), part_b)) {
    const LidarPoint& q = doc->scan().points[p];
    const double v[3] = {q.x, q.y, q.z};
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
  }
  const std::array<double, 3> focal = window->cloudView()->currentCamera().focal_point;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(focal[k], 0.5 * (lo[k] + hi[k]), 1e-6);

  QTest::mouseClick(button("Delete"), Qt::LeftButton);
  EXPECT_TRUE(instanceMembers(doc->labels(), part_b).empty());
  // Every step can be undone, back to the loaded labels.
  while (doc->canUndo()) QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(doc->labels().values(),
            readLabels(dir.file("sequences/00/labels/000000.label"), doc->size()).values());
}

TEST(StudioEditing, UnsavedEditsPromptCancelsDiscardsOrSaves) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  copyRealScan(dir);
  fs::copy_file(test::sharedData("semantickitti/sequences/00/velodyne/000001.bin"),
                dir.file("sequences/00/velodyne/000001.bin"));
  const std::string label_path = dir.file("sequences/00/labels/000000.label");
  {
    auto window = openWindow(dir.path(), StudioOptions().unsavedAnswer("cancel"));
    window->editing()->applyToPoints(StrokeMode::kAssignClass, {7, 8});
    window->showScan(1);
    EXPECT_EQ(window->currentIndex(), 0);  // cancelled: still on the edited scan
    EXPECT_TRUE(window->editing()->isDirty());
    EXPECT_FALSE(window->close());
    window->editing()->close(true);  // leave no journal for the next window
  }
  {
    auto window = openWindow(dir.path(), StudioOptions().unsavedAnswer("discard"));
    window->session()->palette()->setCurrentClass(50);
    window->editing()->applyToPoints(StrokeMode::kAssignClass, {7, 8});
    const std::string journal = window->editing()->document()->journalPath();
    EXPECT_TRUE(fs::exists(journal));
    QSignalSpy shown(window.get(), &MainWindow::scanShown);
    window->showScan(1);
    ASSERT_TRUE(test::waitForScan(*window, shown, 1));
    EXPECT_FALSE(fs::exists(journal));  // discarded: no recovery offered later
  }
  auto window = openWindow(dir.path(), StudioOptions().unsavedAnswer("save"));
  EXPECT_NE(window->editing()->document()->labels().semantic(7), 50u);
  window->session()->palette()->setCurrentClass(50);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {7, 8});
  EXPECT_TRUE(window->close());
  EXPECT_EQ(readLabels(label_path, window->currentScan()->pointCount()).semantic(8), 50u);
}

// The child half of the crash test: runs only when the parent starts it with the dataset path.
TEST(StudioCrashChild, EditsWaitsForTheAutosaveAndHangs) {
  const char* dataset = std::getenv("LPS_CRASH_CHILD_DATASET");
  if (!dataset) GTEST_SKIP() << "started by StudioEditing.KilledSessionIsRecovered only";
  LPS_REQUIRE_DISPLAY();
  auto window =
      openWindow(dataset, StudioOptions().editingOptions(
                              EditingOptions().autosaveSyncSeconds(0.05).autosaveTimerMs(20)));
  // A range-image brush stroke across a few pixels, through the real mouse events.
  QTest::keyClick(window.get(), Qt::Key_1);
  window->session()->palette()->setCurrentClass(70);
  RangeImageView* view = window->rangeView();
  const int width = view->imageWidth();
  view->setZoom(4.0, view->pixelCentre(40 * width + 500));
  sendMouse(view, QEvent::MouseButtonPress, view->pixelCentre(40 * width + 495), Qt::LeftButton,
            Qt::LeftButton);
  for (int c = 496; c <= 505; ++c) {
    sendMouse(view, QEvent::MouseMove, view->pixelCentre(40 * width + c), Qt::NoButton,
              Qt::LeftButton);
  }
  sendMouse(view, QEvent::MouseButtonRelease, view->pixelCentre(40 * width + 505), Qt::LeftButton,
            Qt::NoButton);
  const AnnotationDocument* doc = window->editing()->document();
  ASSERT_TRUE(doc->isDirty());
  // The autosave timer fsyncs the journal (records are in the file at once; this is the sync).
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return doc->journal() && !doc->journal()->hasUnsyncedRecords(); }, 30000));
  const std::string expected = std::string(dataset) + "/expected.label";
  ASSERT_TRUE(writeLabelFile(expected, doc->labels()));
  test::writeRawFile(std::string(dataset) + "/ready", "1", 1);
  // Hangs in the event loop until the parent kills it (or gives up after ten minutes).
  QEventLoop hang;
  QTimer::singleShot(600000, &hang, &QEventLoop::quit);
  hang.exec();
}

TEST(StudioEditing, KilledSessionIsRecoveredFromTheAutosaveJournal) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  copyRealScan(dir);
  QProcess child;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("LPS_CRASH_CHILD_DATASET", QString::fromStdString(dir.path()));
  child.setProcessEnvironment(env);
  child.setProcessChannelMode(QProcess::ForwardedChannels);
  child.start(QCoreApplication::applicationFilePath(),
              {"--gtest_filter=StudioCrashChild.EditsWaitsForTheAutosaveAndHangs"});
  ASSERT_TRUE(child.waitForStarted(10000));
  (void)QTest::qWaitFor(  // the assertion below says which of the two ended the wait
      [&] { return fs::exists(dir.file("ready")) || child.state() != QProcess::Running; }, 60000);
  ASSERT_TRUE(fs::exists(dir.file("ready"))) << "the child did not finish its edits";
  ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
  ASSERT_TRUE(child.waitForFinished(10000));
  const std::string label_path = dir.file("sequences/00/labels/000000.label");
  const std::string journal = journalPathFor(label_path);
  ASSERT_TRUE(fs::exists(journal));

  auto window = openWindow(dir.path(), StudioOptions().recoveryAnswer("recover"));
  const AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  const PanopticLabels expected = readLabels(dir.file("expected.label"), doc->size());
  const PanopticLabels on_disk = readLabels(label_path, doc->size());
  EXPECT_NE(expected.values(), on_disk.values());  // the edits never reached the label file
  EXPECT_EQ(doc->labels().values(), expected.values());
  EXPECT_TRUE(doc->isDirty());
  // The recovered edit can be undone, and a save makes it final and removes the journal.
  ASSERT_TRUE(window->session()->saveLabels());
  EXPECT_FALSE(fs::exists(journal));
  EXPECT_EQ(readLabels(label_path, doc->size()).values(), expected.values());
}

// Makes the README picture of an edit in progress when LPS_EDIT_SCREENSHOT names the PNG:
//   LPS_EDIT_SCREENSHOT=resources/images/studio-editing.png xvfb-run -a -s "-screen 0 1920x1080x24"
//     build/tests/widgets/test_studio_editing --gtest_filter=StudioScreenshot.*
TEST(StudioScreenshot, EditInProgress) {
  const char* target = std::getenv("LPS_EDIT_SCREENSHOT");
  if (!target) GTEST_SKIP() << "set LPS_EDIT_SCREENSHOT to write the README screenshot";
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  copyRealScan(dir);
  auto window = openWindow(dir.path(), StudioOptions());
  window->resize(1600, 1000);
  window->cloudView()->applyCameraPreset(CameraPreset::kOrbit, 35.0);
  RangeImageView* view = window->rangeView();
  const int w = view->imageWidth();
  // Relabel a stretch of the scene as a new "other-vehicle" instance with the range brush.
  QTest::keyClick(window.get(), Qt::Key_5, Qt::ShiftModifier);
  QTest::keyClick(window.get(), Qt::Key_1);
  window->session()->setBrushRadius(4.f);
  sendMouse(view, QEvent::MouseButtonPress, view->pixelCentre(36 * w + 980), Qt::LeftButton,
            Qt::LeftButton, Qt::ShiftModifier);
  for (int c = 980; c <= 1090; c += 2) {
    sendMouse(view, QEvent::MouseMove, view->pixelCentre((34 + (c / 10) % 5) * w + c), Qt::NoButton,
              Qt::LeftButton);
  }
  sendMouse(view, QEvent::MouseButtonRelease, view->pixelCentre(36 * w + 1090), Qt::LeftButton,
            Qt::NoButton);
  // The brush outline stays under the cursor, as while painting.
  sendMouse(view, QEvent::MouseMove, view->pixelCentre(38 * w + 1100), Qt::NoButton, Qt::NoButton);
  QTest::qWait(400);
  ASSERT_TRUE(window->screenshot().save(QString::fromLocal8Bit(target)));
}

}  // namespace
}  // namespace lps

// The aggregated view on a simulated sequence: load a window of scans, draw a box with the 3D
// view's box tool, save, and check every scan's .label on disk against the points the box
// covered (expanded from drawn voxels to all their original points); then a new instance over
// several scans, undo, and the files back to their original bytes.

#include <gtest/gtest.h>

#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTest>
#include <QToolBar>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "model/io/LabelFile.h"
#include "tests/aggregation/SimulatedSequenceFiles.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/aggregation/AggregateClickSegmenting.h"
#include "widgets/aggregation/AggregateWindow.h"
#include "widgets/assist/ClickSelection.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/ClassPaletteDock.h"

namespace lps {
namespace {

constexpr std::size_t kScans = 5;

// A simulated sequence 00 in a temporary dataset folder.
struct SimulatedDataset {
  test::TempDir dir;
  SimulatedDataset(int scans, uint64_t seed) {
    test::writeSimulatedTestSequence(folder(), scans, seed);
  }
  std::string root() const { return dir.path(); }
  std::string folder() const { return dir.file("sequences/00"); }
  std::string labelPath(std::size_t scan) const {
    std::string frame = std::to_string(scan);
    return folder() + "/labels/" + std::string(6 - frame.size(), '0') + frame + ".label";
  }
};

class AggregateWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    LPS_REQUIRE_DISPLAY();
    for (std::size_t s = 0; s < kScans; ++s) {
      original_bytes_.push_back(test::readWholeFileForTest(sim.labelPath(s)));
      auto labels = readLabelFile(sim.labelPath(s));
      ASSERT_TRUE(labels) << labels.message();
      original_.push_back(*labels);
    }
    window_ = std::make_unique<AggregateWindow>(test::studioSchema(),
                                                AggregateWindowOptions().unsavedAnswer("discard"));
    window_->resize(900, 700);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    QApplication::setActiveWindow(window_.get());  // window shortcuts need an active window
    QSignalSpy loaded(window_.get(), &AggregateWindow::loaded);
    window_->openWindow(QString::fromStdString(sim.root()), "00", 0, kScans - 1);
    ASSERT_TRUE(loaded.wait(60000));
    ASSERT_TRUE(loaded.front().at(0).toBool()) << loaded.front().at(1).toString().toStdString();
    // Layout and the first render settle the view's size and camera before strokes: run the
    // layout and resize events the load posted, then render once.
    QApplication::sendPostedEvents();
    QApplication::processEvents();
    window_->view()->renderNow();
    window_->setTool(CloudTool::kBox);
    // These tests check strokes through all depths; VisibleOnly below checks the default.
    window_->setVisibleOnly(false);
  }

  // Draws a box with the 3D view's box tool, holding `modifiers`.
  void dragBox(const QRect& box, Qt::KeyboardModifiers modifiers) {
    PointCloudView* view = window_->view();
    QTest::mousePress(view, Qt::LeftButton, modifiers, box.topLeft());
    QMouseEvent move(QEvent::MouseMove, box.bottomRight(), Qt::NoButton, Qt::LeftButton, modifiers);
    QApplication::sendEvent(view, &move);
    QTest::mouseRelease(view, Qt::LeftButton, modifiers, box.bottomRight());
  }

  // Original points per scan under a box of the view (what a box stroke edits).
  std::vector<std::vector<uint32_t>> pointsUnder(const QRect& box) const {
    // The tool's box runs from the press to the release position (QRect::bottomRight).
    const auto drawn = window_->displayPointsInBox(QRectF(box.topLeft(), box.bottomRight()));
    return window_->aggregate()->splitByScan(window_->displaySubset().expand(drawn));
  }

  SimulatedDataset sim{static_cast<int>(kScans), 17};
  std::vector<std::string> original_bytes_;
  std::vector<PanopticLabels> original_;
  std::unique_ptr<AggregateWindow> window_;
};

TEST_F(AggregateWindowTest, BoxStrokeAssignsClassInEveryScanAndSavesEachLabelFile) {
  const QRect box(380, 300, 140, 100);
  const auto expected = pointsUnder(box);
  std::size_t scans_hit = 0;
  for (const auto& points : expected) scans_hit += points.empty() ? 0 : 1;
  ASSERT_GE(scans_hit, 2u) << "the box should cover points of several scans";

  window_->setCurrentClass(72);  // terrain
  QSignalSpy edited(window_.get(), &AggregateWindow::edited);
  dragBox(box, Qt::NoModifier);
  ASSERT_EQ(edited.count(), 1);
  auto saved = window_->save();
  ASSERT_TRUE(saved) << saved.message();
  EXPECT_EQ(*saved, scans_hit);

  for (std::size_t s = 0; s < kScans; ++s) {
    auto on_disk = readLabelFile(sim.labelPath(s));
    ASSERT_TRUE(on_disk) << on_disk.message();
    const std::set<uint32_t> covered(expected[s].begin(), expected[s].end());
    for (uint32_t i = 0; i < on_disk->size(); ++i) {
      ASSERT_EQ(on_disk->raw(i),
                covered.count(i) ? PanopticLabels::compose(72, 0) : original_[s].raw(i))
          << "scan " << s << " point " << i;
    }
  }

  // One undo, save: the files are the original bytes again.
  ASSERT_TRUE(window_->undo());
  ASSERT_TRUE(window_->save());
  for (std::size_t s = 0; s < kScans; ++s) {
    EXPECT_EQ(test::readWholeFileForTest(sim.labelPath(s)), original_bytes_[s]) << "scan " << s;
  }
}

// A label file saved by someone else after the window read it: with the answer "copy" the save
// writes the others, leaves that file as they wrote it and puts this window's labels for it in
// NNNNNN.mine.label beside it.
TEST_F(AggregateWindowTest, SaveKeepsAFileChangedOnDiskAndCopiesTheEditsBesideIt) {
  window_ = std::make_unique<AggregateWindow>(
      test::studioSchema(),
      AggregateWindowOptions().unsavedAnswer("discard").diskChangeAnswer("copy"));
  window_->resize(900, 700);
  window_->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
  QSignalSpy loaded(window_.get(), &AggregateWindow::loaded);
  window_->openWindow(QString::fromStdString(sim.root()), "00", 0, kScans - 1);
  ASSERT_TRUE(loaded.wait(60000));
  ASSERT_TRUE(loaded.front().at(0).toBool());
  // Every drawn point: every point of every scan becomes terrain.
  std::vector<uint32_t> drawn(window_->displaySubset().voxelCount());
  for (uint32_t v = 0; v < drawn.size(); ++v) drawn[v] = v;
  window_->setCurrentClass(72);
  ASSERT_TRUE(window_->applyToDisplayPoints(drawn, StrokeMode::kAssignClass));

  PanopticLabels theirs = original_[1];
  theirs.set(0, PanopticLabels::compose(48, 0));
  ASSERT_TRUE(writeLabelFile(sim.labelPath(1), theirs));
  const std::string their_bytes = test::readWholeFileForTest(sim.labelPath(1));
  auto saved = window_->save();
  ASSERT_FALSE(saved);
  EXPECT_NE(saved.message().find("saved to " + sim.folder() + "/labels/000001.mine.label"),
            std::string::npos)
      << saved.message();
  EXPECT_EQ(test::readWholeFileForTest(sim.labelPath(1)), their_bytes);
  auto copy = readLabelFile(sim.folder() + "/labels/000001.mine.label");
  ASSERT_TRUE(copy) << copy.message();
  EXPECT_EQ(copy->raw(0), PanopticLabels::compose(72, 0));
  for (std::size_t s : {0u, 2u, 3u, 4u}) {
    auto on_disk = readLabelFile(sim.labelPath(s));
    ASSERT_TRUE(on_disk);
    EXPECT_EQ(on_disk->raw(0), PanopticLabels::compose(72, 0)) << "scan " << s;
  }
}

TEST_F(AggregateWindowTest, ShiftBoxMakesOneInstanceAcrossScans) {
  const QRect box(300, 250, 300, 200);
  const auto expected = pointsUnder(box);
  window_->setCurrentClass(10);  // car
  dragBox(box, Qt::ShiftModifier);
  ASSERT_TRUE(window_->save());
  std::set<uint32_t> ids;
  std::size_t scans_hit = 0;
  for (std::size_t s = 0; s < kScans; ++s) {
    auto on_disk = readLabelFile(sim.labelPath(s));
    ASSERT_TRUE(on_disk) << on_disk.message();
    scans_hit += expected[s].empty() ? 0 : 1;
    for (uint32_t i : expected[s]) {
      ASSERT_EQ(on_disk->semantic(i), 10u);
      ids.insert(on_disk->instance(i));
    }
  }
  ASSERT_GE(scans_hit, 2u);
  EXPECT_EQ(ids.size(), 1u) << "one sequence id in every scan";
  EXPECT_NE(*ids.begin(), 0u);
  window_->setColouring(AggregateColouring::kInstance);
  EXPECT_EQ(window_->colouring(), AggregateColouring::kInstance);
}

TEST_F(AggregateWindowTest, BrushStrokeIsOneEditOverEveryScan) {
  window_->setTool(CloudTool::kBrush);
  PointCloudView* view = window_->view();
  const QPoint from(420, 330), to(480, 350);
  // Drawn points within the brush radius (20 px) of the path between the two samples (a swept
  // disk, not two dabs 63 px apart), expanded to their voxels: the foot of the perpendicular on
  // the segment, clamped to its ends.
  const ScreenProjection projection = view->projectDrawnPoints();
  const double sx = to.x() - from.x(), sy = to.y() - from.y();
  std::vector<uint32_t> drawn;
  for (uint32_t i = 0; i < projection.depth.size(); ++i) {
    if (projection.depth[i] <= 0.f) continue;
    const double px = projection.x[i] - from.x(), py = projection.y[i] - from.y();
    const double t = std::clamp((px * sx + py * sy) / (sx * sx + sy * sy), 0.0, 1.0);
    if (std::hypot(px - t * sx, py - t * sy) <= 20.0) drawn.push_back(i);
  }
  // The path covers points that neither sample's disk does.
  const auto dabs = pointsInScreenCircle(projection, {}, from.x(), from.y(), 20.f).size() +
                    pointsInScreenCircle(projection, {}, to.x(), to.y(), 20.f).size();
  ASSERT_GT(drawn.size(), dabs);
  const auto expected = window_->aggregate()->splitByScan(window_->displaySubset().expand(drawn));

  std::size_t scans_hit = 0;
  for (const auto& points : expected) scans_hit += points.empty() ? 0 : 1;
  ASSERT_GE(scans_hit, 2u);
  window_->setCurrentClass(48);  // sidewalk
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, from);
  QMouseEvent move(QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(view, &move);
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, to);
  ASSERT_TRUE(window_->annotation()->canUndo());
  for (std::size_t s = 0; s < kScans; ++s) {
    const std::set<uint32_t> covered(expected[s].begin(), expected[s].end());
    const PanopticLabels& labels = window_->annotation()->document(s).labels();
    for (uint32_t i = 0; i < labels.size(); ++i) {
      ASSERT_EQ(labels.raw(i),
                covered.count(i) ? PanopticLabels::compose(48, 0) : original_[s].raw(i));
    }
  }
  ASSERT_TRUE(window_->undo());
  EXPECT_FALSE(window_->annotation()->canUndo());
}

TEST_F(AggregateWindowTest, LassoStrokeEditsThePointsInsideThePolygon) {
  window_->setTool(CloudTool::kLasso);
  PointCloudView* view = window_->view();
  const std::vector<QPoint> corners = {{400, 280}, {560, 300}, {470, 420}};
  const std::vector<float> xs = {400.f, 560.f, 470.f}, ys = {280.f, 300.f, 420.f};
  const auto drawn = pointsInScreenPolygon(view->projectDrawnPoints(), {}, xs, ys);
  const auto expected = window_->aggregate()->splitByScan(window_->displaySubset().expand(drawn));
  ASSERT_FALSE(drawn.empty());

  window_->setCurrentClass(70);  // vegetation
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, corners[0]);
  for (std::size_t k = 1; k < corners.size(); ++k) {
    QMouseEvent move(QEvent::MouseMove, corners[k], Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view, &move);
  }
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, corners.back());
  for (std::size_t s = 0; s < kScans; ++s) {
    const std::set<uint32_t> covered(expected[s].begin(), expected[s].end());
    const PanopticLabels& labels = window_->annotation()->document(s).labels();
    for (uint32_t i = 0; i < labels.size(); ++i) {
      ASSERT_EQ(labels.raw(i),
                covered.count(i) ? PanopticLabels::compose(70, 0) : original_[s].raw(i));
    }
  }
}

TEST_F(AggregateWindowTest, PickedInstanceGetsTheClassInEveryScan) {
  // A drawn point of a thing instance that the window shows in several scans.
  const AggregateAnnotation& annotation = *window_->annotation();
  const auto& shown = window_->displaySubset().displayPoints();
  uint32_t id = 0;
  for (uint32_t v = 0; v < shown.size() && id == 0; ++v) {
    const uint32_t label = annotation.labelOf(shown[v]);
    const uint32_t semantic = PanopticLabels::semanticOf(label);
    if (PanopticLabels::instanceOf(label) == 0 || (semantic != 10 && semantic != 252)) continue;
    if (annotation.scansWithInstance(PanopticLabels::instanceOf(label)).size() < 2) continue;
    id = window_->pickInstance(v);
    EXPECT_EQ(id, PanopticLabels::instanceOf(label));
  }
  ASSERT_NE(id, 0u) << "the simulated window shows a car in two scans";
  window_->setCurrentClass(18);  // truck
  ASSERT_TRUE(window_->propagateClassToPickedInstance());
  ASSERT_TRUE(window_->save());
  for (std::size_t s = 0; s < kScans; ++s) {
    auto on_disk = readLabelFile(sim.labelPath(s));
    ASSERT_TRUE(on_disk) << on_disk.message();
    for (uint32_t i = 0; i < on_disk->size(); ++i) {
      const uint32_t before = original_[s].raw(i);
      const uint32_t semantic = PanopticLabels::semanticOf(before);
      if (PanopticLabels::instanceOf(before) == id && (semantic == 10 || semantic == 252)) {
        ASSERT_EQ(on_disk->raw(i), PanopticLabels::compose(semantic == 252 ? 258 : 18, id));
      } else {
        ASSERT_EQ(on_disk->raw(i), before);
      }
    }
  }
  ASSERT_TRUE(window_->markPickedInstanceMoving(true));
  for (std::size_t s : window_->annotation()->scansWithInstance(id)) {
    const PanopticLabels& labels = window_->annotation()->document(s).labels();
    for (uint32_t i = 0; i < labels.size(); ++i) {
      if (labels.instance(i) == id) {
        ASSERT_EQ(labels.semantic(i), 258u);
      }
    }
  }
}

// Issue 19 item 13: the preview while a box is held is the number of original points (and of
// scans) the release then edits; with "visible only" (the default) a box takes the points in front
// and marks edited exactly the scans those points belong to.
TEST_F(AggregateWindowTest, BoxPreviewCountsThePointsAndScansTheReleaseEdits) {
  const QRect box(380, 300, 140, 100);
  const auto expected = pointsUnder(box);
  std::size_t points = 0, scans = 0;
  for (const auto& p : expected) {
    points += p.size();
    scans += p.empty() ? 0 : 1;
  }
  ASSERT_GT(points, 0u);
  PointCloudView* view = window_->view();
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, box.topLeft());
  QMouseEvent move(QEvent::MouseMove, box.bottomRight(), Qt::NoButton, Qt::LeftButton,
                   Qt::NoModifier);
  QApplication::sendEvent(view, &move);
  EXPECT_TRUE(
      window_->statusText().contains(QString("%1 points in %2 scans").arg(points).arg(scans)))
      << window_->statusText().toStdString();
  EXPECT_FALSE(window_->annotation()->canUndo()) << "nothing changes before the release";
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, box.bottomRight());
  EXPECT_EQ(window_->annotation()->dirtyScans().size(), scans);
}

TEST_F(AggregateWindowTest, VisibleOnlyTakesThePointsInFrontAndMarksOnlyTheirScans) {
  window_->setVisibleOnly(false);
  const QRect box(300, 250, 300, 200);
  const auto through = pointsUnder(box);
  // The V key, as in the main window.
  QTest::keyClick(window_.get(), Qt::Key_V);
  ASSERT_TRUE(window_->visibleOnly());
  const auto front = pointsUnder(box);
  // Independent check of "in front": a visible drawn point is no farther than the depth the
  // view rendered at its pixel (plus the depth test's tolerance), so it is among the all-depth
  // ones.
  std::size_t n_through = 0, n_front = 0;
  std::vector<std::size_t> front_scans;
  for (std::size_t s = 0; s < kScans; ++s) {
    const std::set<uint32_t> all(through[s].begin(), through[s].end());
    for (uint32_t p : front[s]) ASSERT_TRUE(all.count(p)) << "scan " << s << " point " << p;
    n_through += through[s].size();
    n_front += front[s].size();
    if (!front[s].empty()) front_scans.push_back(s);
  }
  ASSERT_GT(n_front, 0u);
  EXPECT_LT(n_front, n_through) << "the aggregate overlaps: some points are behind others";
  window_->setCurrentClass(72);
  dragBox(box, Qt::NoModifier);
  EXPECT_EQ(window_->annotation()->dirtyScans(), front_scans);
}

TEST_F(AggregateWindowTest, PaletteKeysPickTheClassesOfTheMainPalette) {
  for (const PaletteEntry& entry : paletteEntries(test::studioSchema())) {
    if (entry.key.isEmpty() || entry.raw == 0) continue;
    window_->setCurrentClass(0);
    QTest::keySequence(window_.get(), entry.key);
    EXPECT_EQ(window_->currentClass(), entry.raw) << entry.key.toString().toStdString();
  }
}

TEST_F(AggregateWindowTest, PropagateClassIsOnScreenAt1200Pixels) {
  window_->resize(1200, 800);
  QApplication::sendPostedEvents();
  QApplication::processEvents();
  bool shown = false;
  for (QToolBar* bar : window_->findChildren<QToolBar*>()) {
    for (QAction* action : bar->actions()) {
      if (action->text() != QObject::tr("Propagate class")) continue;
      QWidget* button = bar->widgetForAction(action);
      shown = button && button->isVisible() && bar->rect().contains(button->geometry()) &&
              bar->isVisible();
    }
  }
  EXPECT_TRUE(shown) << "not in the toolbar's overflow menu";
}

TEST_F(AggregateWindowTest, EscapeClosesTheWindowAndCtrlWToo) {
  QTest::keyClick(window_.get(), Qt::Key_Escape);
  EXPECT_TRUE(QTest::qWaitFor([&] { return !window_->isVisible(); }, 5000));
  window_->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
  QApplication::setActiveWindow(window_.get());
  QTest::keyClick(window_.get(), Qt::Key_W, Qt::ControlModifier);
  EXPECT_TRUE(QTest::qWaitFor([&] { return !window_->isVisible(); }, 5000));
}

TEST(AggregateWindowStart, StrokesStartWithAClassNotUnlabelled) {
  LPS_REQUIRE_DISPLAY();
  AggregateWindow plain(test::studioSchema());
  EXPECT_NE(plain.currentClass(), 0u) << "a first stroke must not erase labels";
  AggregateWindow from_palette(test::studioSchema(), AggregateWindowOptions().startClass(70));
  EXPECT_EQ(from_palette.currentClass(), 70u);
}

TEST(AggregateWindowStart, ACameraTurnWhileLoadingIsKept) {
  LPS_REQUIRE_DISPLAY();
  SimulatedDataset sim(3, 5);
  AggregateWindow window(test::studioSchema());
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy loaded(&window, &AggregateWindow::loaded);
  window.openWindow(QString::fromStdString(sim.root()), "00", 0, 2);
  // The user turns the camera while the scans load (what a Navigate drag does to it).
  window.view()->orbitCamera(40.0, -20.0);
  const CameraPose turned = window.view()->currentCamera();
  ASSERT_TRUE(loaded.wait(60000));
  ASSERT_TRUE(loaded.front().at(0).toBool());
  const CameraPose now = window.view()->currentCamera();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(now.position[k], turned.position[k], 1e-6) << "axis " << k;
  }
}

TEST(AggregateWindowLoading, MissingPosesIsReported) {
  LPS_REQUIRE_DISPLAY();
  SimulatedDataset sim(2, 3);
  std::filesystem::remove(sim.folder() + "/poses.txt");
  AggregateWindow window(test::studioSchema());
  QSignalSpy loaded(&window, &AggregateWindow::loaded);
  window.openWindow(QString::fromStdString(sim.root()), "00", 0, 1);
  ASSERT_TRUE(loaded.wait(30000));
  EXPECT_FALSE(loaded.front().at(0).toBool());
  EXPECT_TRUE(loaded.front().at(1).toString().contains("no poses.txt"));
  EXPECT_FALSE(window.hasAggregate());
}

// Click-to-segment (K) on the drawn points: a click on the window's largest car selects about
// its drawn points (IoU with the truth of the drawn points' labels), Enter makes one instance of
// the chosen class over the voxels' original points in one undo step, Esc discards the clicks
// and leaves the window open.
TEST_F(AggregateWindowTest, ClickToSegmentSelectsACarAndEnterMakesOneInstance) {
  auto* tool = AggregateClickSegmenting::of(window_.get());
  ASSERT_NE(tool, nullptr);
  QTest::keyClick(window_.get(), Qt::Key_K);
  ASSERT_TRUE(tool->isActive());
  EXPECT_EQ(window_->view()->tool(), CloudTool::kNone);

  // The truth: drawn points grouped by their representative's full label; the largest car.
  const VoxelDisplaySubset& subset = window_->displaySubset();
  const std::vector<uint32_t>& drawn = subset.displayPoints();
  std::map<uint32_t, std::vector<uint32_t>> cars;
  for (uint32_t v = 0; v < drawn.size(); ++v) {
    const uint32_t label = window_->annotation()->labelOf(drawn[v]);
    if (PanopticLabels::semanticOf(label) == 10) cars[label].push_back(v);
  }
  ASSERT_FALSE(cars.empty());
  std::vector<uint32_t> car;
  for (auto& [label, points] : cars) {
    if (points.size() > car.size()) car = points;
  }
  const auto& positions = window_->aggregate()->positions();
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (uint32_t v : car) centre += positions[drawn[v]];
  centre /= static_cast<float>(car.size());
  const uint32_t clicked = *std::min_element(car.begin(), car.end(), [&](uint32_t a, uint32_t b) {
    return (positions[drawn[a]] - centre).norm() < (positions[drawn[b]] - centre).norm();
  });

  emit window_->view()->pointPicked(static_cast<int>(clicked));
  ASSERT_EQ(tool->session()->clicks().size(), 1u);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !tool->session()->selection().empty(); }, 60000));
  const std::vector<uint32_t> selected = tool->session()->selection();
  std::vector<uint32_t> both;
  std::set_intersection(selected.begin(), selected.end(), car.begin(), car.end(),
                        std::back_inserter(both));
  const double iou = double(both.size()) / double(selected.size() + car.size() - both.size());
  EXPECT_GE(iou, 0.8) << selected.size() << " selected, " << car.size() << " true";
  RecordProperty("car_iou_after_one_click", std::to_string(iou));
  RecordProperty("drawn_points", std::to_string(drawn.size()));

  const std::vector<uint32_t> before = window_->annotation()->aggregateLabels();
  window_->setCurrentClass(10);
  QSignalSpy edited(window_.get(), &AggregateWindow::edited);
  QTest::keyClick(window_.get(), Qt::Key_Return);
  ASSERT_EQ(edited.count(), 1);
  EXPECT_TRUE(tool->session()->clicks().empty());
  const std::vector<uint32_t> expanded = subset.expand(selected);
  const std::vector<uint32_t> after = window_->annotation()->aggregateLabels();
  const uint32_t made = after[expanded.front()];
  EXPECT_EQ(PanopticLabels::semanticOf(made), 10u);
  EXPECT_GT(PanopticLabels::instanceOf(made), 0u);
  for (uint32_t i = 0; i < after.size(); ++i) {
    const bool in = std::binary_search(expanded.begin(), expanded.end(), i);
    ASSERT_EQ(after[i], in ? made : before[i]) << i;
  }
  ASSERT_TRUE(window_->undo());
  EXPECT_EQ(window_->annotation()->aggregateLabels(), before);

  emit window_->view()->pointPicked(static_cast<int>(clicked));
  ASSERT_FALSE(tool->session()->selection().empty());
  QTest::keyClick(window_.get(), Qt::Key_Escape);
  EXPECT_TRUE(tool->session()->clicks().empty());
  EXPECT_TRUE(window_->isVisible());  // Esc is the tool's while it is on
  EXPECT_EQ(window_->annotation()->aggregateLabels(), before);
}

TEST(AggregateWindowMenu, MainWindowOffersAggregateScansInTheViewMenu) {
  LPS_REQUIRE_DISPLAY();
  LpsStudioWindow window(test::studioSchema(),
                         StudioOptions().useSettings(false).errorDialogs(false));
  auto* action = window.findChild<QAction*>("AggregateScansAction");
  ASSERT_NE(action, nullptr);
  bool in_view_menu = false;
  for (QMenu* menu : window.menuBar()->findChildren<QMenu*>()) {
    if (menu->title() == QObject::tr("&View")) in_view_menu = menu->actions().contains(action);
  }
  EXPECT_TRUE(in_view_menu);
}

TEST(AggregateWindowRange, WindowStartingAtStaysInsideTheSequence) {
  EXPECT_EQ(windowStartingAt(3, 5, 20).first, 3u);
  EXPECT_EQ(windowStartingAt(3, 5, 20).last, 7u);
  EXPECT_EQ(windowStartingAt(18, 5, 20).first, 15u);
  EXPECT_EQ(windowStartingAt(18, 5, 20).last, 19u);
  EXPECT_EQ(windowStartingAt(0, 50, 10).last, 9u);
}

}  // namespace
}  // namespace lps

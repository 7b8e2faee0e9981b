// The click-to-segment tool (K) in the lps-studio window (run under xvfb-run), on the real scan 0
// opened without labels and scored against its ground truth: a click on a car selects that car
// (IoU with the true instance), a Ctrl+click takes back the part a slipped click added, Enter makes
// one new instance of the palette class that one Ctrl+Z takes back exactly, Shift+Enter adds to
// the active instance in one step, Esc and another tool discard the clicks and leave the labels.

#include <gtest/gtest.h>

#include <QApplication>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <map>
#include <set>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "tests/assist/AssistWindow.h"
#include "widgets/assist/ClickSegmenting.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/selection/ViewSelectionModel.h"

namespace lps {
namespace {

constexpr uint32_t kCar = 10;

struct TrueCar {
  std::vector<uint32_t> points;  // ascending
  int pixel = -1;                // a range-image pixel whose closest point lies on the car
};

// The scan's true cars with at least 200 points, largest first; each with the pixel of its
// point nearest to the car's centroid among the points a pixel shows first.
std::vector<TrueCar> trueCars(const MainWindow& window) {
  const ViewedScan& shown = *window.currentScan();
  auto truth = readLabelFile(test::sharedData(test::kAssistLabels0), shown.pointCount());
  EXPECT_TRUE(truth) << truth.message();
  if (!truth) return {};
  std::map<uint32_t, TrueCar> cars;
  for (uint32_t i = 0; i < shown.pointCount(); ++i) {
    if (truth->semantic(i) == kCar) cars[truth->instance(i)].points.push_back(i);
  }
  std::vector<TrueCar> out;
  for (auto& [id, car] : cars) {
    if (car.points.size() < 200) continue;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    for (uint32_t p : car.points) {
      const LidarPoint& q = shown.scan.points[p];
      centre += Eigen::Vector3f(q.x, q.y, q.z);
    }
    centre /= static_cast<float>(car.points.size());
    float best = 1e9f;
    for (int px = 0; px < shown.image.pixelCount(); ++px) {
      const int32_t p = shown.image.closestPoint(px);
      if (p < 0 || !std::binary_search(car.points.begin(), car.points.end(), uint32_t(p))) continue;
      const LidarPoint& q = shown.scan.points[p];
      const float d = (Eigen::Vector3f(q.x, q.y, q.z) - centre).norm();
      if (d < best) best = d, car.pixel = px;
    }
    if (car.pixel >= 0) out.push_back(std::move(car));
  }
  std::sort(out.begin(), out.end(),
            [](const TrueCar& a, const TrueCar& b) { return a.points.size() > b.points.size(); });
  return out;
}

std::size_t overlap(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  std::vector<uint32_t> both;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  return both.size();
}

double iou(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  const std::size_t inter = overlap(a, b);
  return a.empty() && b.empty() ? 1.0 : double(inter) / double(a.size() + b.size() - inter);
}

struct ToolWindow {
  test::TempDir dir;
  std::unique_ptr<MainWindow> window;
  ClickSegmenting* tool = nullptr;
  std::vector<TrueCar> cars;
};

// The window on the unlabelled scan 0 with K pressed (the graph may still be building).
void openWithTool(ToolWindow& w, int scans = 1) {
  w.window = test::openUnlabelledScan(w.dir, scans);
  w.tool = ClickSegmenting::of(w.window.get());
  ASSERT_NE(w.tool, nullptr);
  w.cars = trueCars(*w.window);
  ASSERT_FALSE(w.cars.empty());
  QTest::keyClick(w.window.get(), Qt::Key_K);
  ASSERT_TRUE(w.tool->isActive());
}

std::vector<uint32_t> windowSelection(const MainWindow& window) {
  std::vector<int32_t> s = window.selection()->selectedPoints();
  std::sort(s.begin(), s.end());
  return std::vector<uint32_t>(s.begin(), s.end());
}

TEST(ClickSegmentingWindow, AClickSelectsTheCarAndEnterMakesOneInstanceThatCtrlZUndoes) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  ToolWindow w;
  openWithTool(w);
  if (HasFatalFailure()) return;
  AnnotationDocument* doc = w.window->editing()->document();
  ASSERT_NE(doc, nullptr);
  const TrueCar& car = w.cars.front();

  // Clicked at once: the graph of the scan takes about a second, the click waits for it.
  emit w.window->rangeView()->pixelClicked(car.pixel);
  ASSERT_EQ(w.tool->clicks().size(), 1u);
  EXPECT_TRUE(w.tool->clicks().front().positive);
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return w.tool->isReady() && !w.tool->selection().empty(); }, 60000));
  const std::vector<uint32_t> selected = w.tool->selection();
  EXPECT_GE(iou(selected, car.points), 0.85)
      << selected.size() << " selected, " << car.points.size() << " true";
  RecordProperty("car_iou_after_one_click", std::to_string(iou(selected, car.points)));
  // The preview is the window's selection.
  EXPECT_TRUE(QTest::qWaitFor([&] { return windowSelection(*w.window) == selected; }, 5000));

  const PanopticLabels before = doc->labels();
  w.window->editing()->setCurrentClass(kCar);
  QTest::keyClick(w.window.get(), Qt::Key_Return);
  ASSERT_TRUE(doc->canUndo());
  EXPECT_TRUE(w.tool->clicks().empty());
  const uint32_t made = doc->labels().instance(selected.front());
  EXPECT_GT(made, 0u);
  for (uint32_t i = 0; i < doc->size(); ++i) {
    const bool in = std::binary_search(selected.begin(), selected.end(), i);
    ASSERT_EQ(doc->labels().raw(i), in ? PanopticLabels::compose(kCar, made) : before.raw(i)) << i;
  }
  QTest::keyClick(w.window.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_FALSE(doc->canUndo());  // the commit was one step
  for (uint32_t i = 0; i < doc->size(); ++i) ASSERT_EQ(doc->labels().raw(i), before.raw(i)) << i;
}

TEST(ClickSegmentingWindow, ACtrlClickTakesAWronglySelectedPartOut) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  ToolWindow w;
  openWithTool(w);
  if (HasFatalFailure()) return;
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.tool->isReady(); }, 60000));
  const ViewedScan& shown = *w.window->currentScan();
  auto truth = readLabelFile(test::sharedData(test::kAssistLabels0), shown.pointCount());
  ASSERT_TRUE(truth) << truth.message();
  const TrueCar& car = w.cars.front();
  emit w.window->rangeView()->pixelClicked(car.pixel);
  const std::vector<uint32_t> first = w.tool->selection();
  ASSERT_GE(iou(first, car.points), 0.85);

  // A slip: a positive click on the nearest thing beside the car that is neither car nor
  // ground (a wall, a hedge, a pole) adds a wrong part.
  const Eigen::Vector3f centre = [&] {
    Eigen::Vector3f c = Eigen::Vector3f::Zero();
    for (uint32_t p : car.points) {
      c += Eigen::Vector3f(shown.scan.points[p].x, shown.scan.points[p].y, shown.scan.points[p].z);
    }
    return Eigen::Vector3f(c / static_cast<float>(car.points.size()));
  }();
  const std::set<uint32_t> skipped = {0, kCar, 40, 44, 48, 49, 60, 72};  // and the ground
  int32_t slip = -1;
  float nearest = 1e9f;
  for (uint32_t i = 0; i < shown.pointCount(); ++i) {
    if (skipped.count(truth->semantic(i))) continue;
    const LidarPoint& q = shown.scan.points[i];
    const float d = (Eigen::Vector3f(q.x, q.y, q.z) - centre).norm();
    if (d < nearest) nearest = d, slip = static_cast<int32_t>(i);
  }
  ASSERT_GE(slip, 0);
  emit w.window->cloudView()->pointPicked(slip);
  std::vector<uint32_t> wrong;  // what the slip added
  std::set_difference(w.tool->selection().begin(), w.tool->selection().end(), first.begin(),
                      first.end(), std::back_inserter(wrong));
  ASSERT_GE(wrong.size(), 20u) << "the slip at " << nearest << " m added too little to test";

  // Ctrl held while the 3D view reports the same point: the negative click overrides the slip,
  // and what the car's click reaches on its own is all that stays (with one click every point
  // within the reach is selected, so nothing the slip added was within the car click's reach).
  QTest::keyPress(w.window->cloudView(), Qt::Key_Control, Qt::ControlModifier);
  emit w.window->cloudView()->pointPicked(slip);
  QTest::keyRelease(w.window->cloudView(), Qt::Key_Control, Qt::ControlModifier);
  ASSERT_EQ(w.tool->clicks().size(), 3u);
  EXPECT_FALSE(w.tool->clicks().back().positive);
  const std::vector<uint32_t>& last = w.tool->selection();
  std::vector<uint32_t> still_wrong;
  std::set_intersection(last.begin(), last.end(), wrong.begin(), wrong.end(),
                        std::back_inserter(still_wrong));
  EXPECT_EQ(still_wrong.size(), 0u) << wrong.size() << " wrong before";
  EXPECT_FALSE(std::binary_search(last.begin(), last.end(), uint32_t(slip)));
  EXPECT_EQ(last, first);
  EXPECT_TRUE(QTest::qWaitFor([&] { return windowSelection(*w.window) == last; }, 5000));
}

TEST(ClickSegmentingWindow, ShiftEnterAddsTheSelectionToTheActiveInstance) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  ToolWindow w;
  openWithTool(w);
  if (HasFatalFailure()) return;
  ASSERT_GE(w.cars.size(), 2u);
  AnnotationDocument* doc = w.window->editing()->document();
  ASSERT_NE(doc, nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.tool->isReady(); }, 60000));
  w.window->editing()->setCurrentClass(kCar);

  QTest::keyClick(w.window.get(), Qt::Key_Return, Qt::ShiftModifier);  // no instance yet
  EXPECT_FALSE(doc->canUndo());
  emit w.window->rangeView()->pixelClicked(w.cars[0].pixel);
  const std::vector<uint32_t> first = w.tool->selection();
  QTest::keyClick(w.window.get(), Qt::Key_Return);
  ASSERT_TRUE(doc->canUndo());
  const uint32_t made = doc->labels().raw(first.front());
  const PanopticLabels after_first = doc->labels();

  emit w.window->rangeView()->pixelClicked(w.cars[1].pixel);
  const std::vector<uint32_t> second = w.tool->selection();
  ASSERT_FALSE(second.empty());
  QTest::keyClick(w.window.get(), Qt::Key_Return, Qt::ShiftModifier);
  for (uint32_t i = 0; i < doc->size(); ++i) {
    const bool in = std::binary_search(second.begin(), second.end(), i);
    ASSERT_EQ(doc->labels().raw(i), in ? made : after_first.raw(i)) << i;
  }
  ASSERT_TRUE(doc->undo());  // one step: back to the first instance alone
  for (uint32_t i = 0; i < doc->size(); ++i) ASSERT_EQ(doc->labels().raw(i), after_first.raw(i));
}

TEST(ClickSegmentingWindow, EscAndAnotherToolDiscardTheClicksAndLeaveTheLabels) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  ToolWindow w;
  openWithTool(w);
  if (HasFatalFailure()) return;
  AnnotationDocument* doc = w.window->editing()->document();
  ASSERT_NE(doc, nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.tool->isReady(); }, 60000));
  const uint64_t revision = doc->revision();

  emit w.window->rangeView()->pixelClicked(w.cars.front().pixel);
  ASSERT_FALSE(w.tool->selection().empty());
  QTest::keyClick(w.window.get(), Qt::Key_Escape);
  EXPECT_TRUE(w.tool->clicks().empty());
  EXPECT_TRUE(w.tool->selection().empty());
  EXPECT_TRUE(w.window->selection()->selectedPoints().empty());
  QTest::keyClick(w.window.get(), Qt::Key_Return);  // nothing left to commit
  EXPECT_EQ(doc->revision(), revision);
  EXPECT_FALSE(doc->canUndo());
  EXPECT_TRUE(w.tool->isActive());

  emit w.window->rangeView()->pixelClicked(w.cars.front().pixel);
  ASSERT_FALSE(w.tool->selection().empty());
  QTest::keyClick(w.window.get(), Qt::Key_1);  // the brush
  EXPECT_FALSE(w.tool->isActive());
  EXPECT_TRUE(w.tool->clicks().empty());
  EXPECT_EQ(doc->revision(), revision);
  for (uint32_t i = 0; i < doc->size(); ++i) ASSERT_EQ(doc->labels().raw(i), 0u) << i;
}

TEST(ClickSegmentingWindow, AnotherScanDiscardsTheClicksAndGetsItsOwnGraph) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  ToolWindow w;
  openWithTool(w, 2);
  if (HasFatalFailure()) return;
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.tool->isReady(); }, 60000));
  emit w.window->rangeView()->pixelClicked(w.cars.front().pixel);
  ASSERT_FALSE(w.tool->selection().empty());

  QSignalSpy shown(w.window.get(), &MainWindow::scanShown);
  QTest::keyClick(w.window.get(), Qt::Key_Right);
  ASSERT_TRUE(test::waitForScan(*w.window, shown, 1));
  EXPECT_TRUE(w.tool->isActive());
  EXPECT_TRUE(w.tool->clicks().empty());
  EXPECT_TRUE(w.tool->selection().empty());
  // The next scan's graph: a click there is answered once it is built.
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.tool->isReady(); }, 60000));
  const RangeImage& image = w.window->currentScan()->image;
  int pixel = image.pixelCount() / 2;
  while (pixel < image.pixelCount() && image.closestPoint(pixel) < 0) ++pixel;
  ASSERT_LT(pixel, image.pixelCount());
  emit w.window->rangeView()->pixelClicked(pixel);
  EXPECT_EQ(w.tool->clicks().size(), 1u);
  EXPECT_FALSE(w.tool->selection().empty());
}

}  // namespace
}  // namespace lps

// Accepting a prediction into a labelled real scan through the window (key A, the instance
// panel's minimum size): a predicted instance never takes an id the scan already uses for another
// object, of any class (a predicted car took the id of a person the annotator had just made), and
// a predicted instance below the minimum size joins the nearest instance of its class (found here
// by brute force over all point pairs) or stays unlabelled, as chosen in the panel.

#include <gtest/gtest.h>

#include <QComboBox>
#include <QSpinBox>
#include <QTest>
#include <limits>
#include <set>

#include "model/annotation/MovingClasses.h"
#include "tests/widgets/StudioDatasets.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/InstancePanelDock.h"
#include "widgets/prelabel/PredictionRun.h"
#include "widgets/prelabel/Prelabelling.h"

namespace lps {
namespace {

// The first `count` points of the labels whose class is `semantic`.
std::vector<uint32_t> firstOfClass(const PanopticLabels& labels, uint32_t semantic,
                                   std::size_t count) {
  std::vector<uint32_t> out;
  for (std::size_t i = 0; i < labels.size() && out.size() < count; ++i) {
    if (labels.semantic(i) == semantic) out.push_back(static_cast<uint32_t>(i));
  }
  return out;
}

// Hands `labels` to the window's pre-labelling as the model's prediction of scan 0.
void predictScanZero(MainWindow& window, const PanopticLabels& labels) {
  auto prediction = std::make_shared<ScanPrediction>();
  prediction->labels = labels;
  prediction->confidence.assign(labels.size(), 0.9f);
  Prelabelling* prelabel = Prelabelling::of(&window);
  ASSERT_NE(prelabel, nullptr);
  emit prelabel->run()->scanPredicted(0, prediction);
}

struct AcceptOnRealScan {
  test::TempDir dir;
  std::unique_ptr<MainWindow> window;
  AnnotationDocument* doc = nullptr;
  AcceptOnRealScan() {
    test::copyLabelledScans(dir, 1);
    window = test::openStudio(dir.path(), StudioOptions());
    doc = window->editing()->document();
  }
  void pressAccept() {
    window->activateWindow();
    QTest::keyClick(window.get(), Qt::Key_A);  // Accept prediction for unlabelled points
  }
};

TEST(StudioAccept, APredictedInstanceNeverTakesTheIdOfAnObjectOfAnotherClass) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  AcceptOnRealScan data;
  ASSERT_NE(data.doc, nullptr);
  // The annotator makes a person out of 25 road points; its id is fresh.
  data.window->session()->palette()->setCurrentClass(30);
  const std::vector<uint32_t> person = firstOfClass(data.doc->labels(), 40, 25);
  ASSERT_EQ(person.size(), 25u);
  data.window->editing()->applyToPoints(StrokeMode::kNewInstance, person);
  const uint32_t person_id = data.doc->labels().instance(person.front());
  ASSERT_NE(person_id, 0u);
  // The model predicts a car with that same id on 30 unlabelled points.
  const std::vector<uint32_t> car = firstOfClass(data.doc->labels(), 0, 30);
  ASSERT_EQ(car.size(), 30u);
  PanopticLabels predicted = data.doc->labels();
  for (uint32_t p : car) predicted.set(p, PanopticLabels::compose(10, person_id));
  predictScanZero(*data.window, predicted);
  const std::vector<uint32_t> before = data.doc->labels().values();

  data.pressAccept();
  const PanopticLabels& after = data.doc->labels();
  const uint32_t car_id = after.instance(car.front());
  for (uint32_t p : car) {
    ASSERT_EQ(after.semantic(p), 10u) << p;
    ASSERT_EQ(after.instance(p), car_id) << "one predicted car, one id";
  }
  EXPECT_NE(car_id, person_id) << "the car took the person's id";
  std::set<uint32_t> car_points(car.begin(), car.end());
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (car_points.count(static_cast<uint32_t>(i))) continue;
    ASSERT_EQ(after.raw(i), before[i]) << "point " << i << " was not accepted";
    ASSERT_NE(after.instance(i), car_id) << "point " << i << " shares the car's id";
  }
}

// Accept (key A) of a 3-point predicted car with the panel's minimum size: the default (20)
// joins it to the nearest car-space instance, "unlabelled" leaves it unlabelled, 0 keeps it.
TEST(StudioAccept, APredictedInstanceBelowTheMinimumSizeJoinsTheNearestOrStaysUnlabelled) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  AcceptOnRealScan data;
  ASSERT_NE(data.doc, nullptr);
  const PanopticLabels labels = data.doc->labels();
  const std::vector<uint32_t> tiny = firstOfClass(labels, 0, 3);
  ASSERT_EQ(tiny.size(), 3u);
  constexpr uint32_t kTinyId = 4321;
  PanopticLabels predicted = labels;
  for (uint32_t p : tiny) predicted.set(p, PanopticLabels::compose(10, kTinyId));
  predictScanZero(*data.window, predicted);

  // Brute force: the car-space instance point closest to any of the three.
  const Scan& scan = data.doc->scan();
  float best = std::numeric_limits<float>::max();
  uint32_t nearest_label = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels.instance(i) == 0 || instanceSpaceOf(labels.semantic(i)) != 10u) continue;
    for (uint32_t p : tiny) {
      const LidarPoint &a = scan.points[i], &b = scan.points[p];
      const float d =
          (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z);
      if (d < best) best = d, nearest_label = labels.raw(i);
    }
  }
  ASSERT_NE(nearest_label, 0u) << "the scan has car instances";

  InstancePanelDock* panel = data.window->session()->instancePanel();
  auto* min_points = panel->findChild<QSpinBox*>("MinInstancePoints");
  auto* rule = panel->findChild<QComboBox*>("SmallPieceRule");
  ASSERT_TRUE(min_points && rule);
  ASSERT_EQ(min_points->value(), 20);
  data.pressAccept();
  for (uint32_t p : tiny) EXPECT_EQ(data.doc->labels().raw(p), nearest_label) << p;
  data.window->undoAction()->trigger();
  ASSERT_EQ(data.doc->labels().values(), labels.values());

  rule->setCurrentIndex(rule->findData(static_cast<int>(SmallPieceRule::kUnlabel)));
  data.pressAccept();
  EXPECT_EQ(data.doc->labels().values(), labels.values()) << "the tiny car stays unlabelled";

  min_points->setValue(0);
  data.pressAccept();
  for (uint32_t p : tiny) {
    EXPECT_EQ(data.doc->labels().semantic(p), 10u) << p;
    EXPECT_EQ(data.doc->labels().instance(p), kTinyId) << p;
  }
}

}  // namespace
}  // namespace lps

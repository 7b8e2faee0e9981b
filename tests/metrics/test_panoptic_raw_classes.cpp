// Raw classes that share a learning class are separate segments, as in the benchmark script
// (evaluate_panoptic.py passes the whole 32-bit label as the segment id; REFERENCE.md section 8).
// The expected segments and figures below are worked out by hand.

#include <gtest/gtest.h>

#include "model/io/ResourcePaths.h"
#include "model/metrics/PanopticEvaluator.h"
#include "tests/metrics/BruteForcePanoptic.h"
#include "tests/metrics/MetricsTestSupport.h"

namespace lps {
namespace {

using test::LabelPair;

// SemanticKITTI raw ids (semantic-kitti.yaml).
constexpr uint32_t kUnlabeled = 0, kCar = 10, kPerson = 30, kRoad = 40, kLaneMarking = 60,
                   kMovingCar = 252, kMovingPerson = 254;

LabelSchema kittiSchema() {
  auto schema = LabelSchema::load(defaultSchemaPath());
  EXPECT_TRUE(schema.isOk()) << (schema.isOk() ? "" : schema.message());
  return *schema;
}

// Columns as LabelPair::add: count, predicted (semantic, instance), GT (semantic, instance).
LabelPair laneMarkingAndMovingScan() {
  LabelPair s;
  s.add(50, kRoad, 0, kUnlabeled, 0);  // GT void: removed before anything is counted
  // Road. GT segments: 40 (300 points), 60 (100). Predicted: 40 (400).
  s.add(300, kRoad, 0, kRoad, 0).add(100, kRoad, 0, kLaneMarking, 0);
  // Car. GT segments: 10|1<<16 (200), 252|1<<16 (100). Predicted: 10|1<<16 (300).
  s.add(200, kCar, 1, kCar, 1).add(100, kCar, 1, kMovingCar, 1);
  // Person. GT segment 254|2<<16 (60), predicted 30|2<<16 (60): other ids, same class, a match.
  s.add(60, kPerson, 2, kMovingPerson, 2);
  return s;
}

TEST(PanopticRawClasses, LaneMarkingAndMovingClassesAreSegmentsOfTheirOwn) {
  const LabelSchema schema = kittiSchema();
  const LabelPair scan = laneMarkingAndMovingScan();
  PanopticEvaluator e(schema);  // min_points 50
  ASSERT_TRUE(e.addScan(scan.gtLabels(), scan.predLabels()).isOk());
  const PanopticScores r = e.results();

  // Road: pred 40 vs GT 40: 300 / (300 + 400 - 300) = 0.75, a TP; pred 40 vs GT 60:
  // 100 / 400 = 0.25, so GT 60 (100 >= 50 points) is a FN.
  const ClassScores* road = r.find("road");
  ASSERT_NE(road, nullptr);
  EXPECT_EQ(road->tp, 1);
  EXPECT_EQ(road->fn, 1);
  EXPECT_EQ(road->fp, 0);
  EXPECT_DOUBLE_EQ(road->sq, 0.75);
  EXPECT_DOUBLE_EQ(road->rq, 1.0 / 1.5);
  EXPECT_DOUBLE_EQ(road->pq, 0.5);
  EXPECT_EQ(road->iou, 1.0);  // semantically lane-marking is road

  // Car: pred 10|1 vs GT 10|1: 200 / 300, a TP; vs GT 252|1: 100 / 300, so GT 252|1 is a FN.
  const ClassScores* car = r.find("car");
  ASSERT_NE(car, nullptr);
  EXPECT_EQ(car->tp, 1);
  EXPECT_EQ(car->fn, 1);
  EXPECT_EQ(car->fp, 0);
  EXPECT_DOUBLE_EQ(car->sq, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(car->rq, 1.0 / 1.5);
  EXPECT_DOUBLE_EQ(car->pq, 4.0 / 9.0);
  EXPECT_EQ(car->iou, 1.0);

  const ClassScores* person = r.find("person");
  ASSERT_NE(person, nullptr);
  EXPECT_EQ(person->tp, 1);
  EXPECT_EQ(person->fn, 0);
  EXPECT_EQ(person->fp, 0);
  EXPECT_EQ(person->pq, 1.0);

  // The 16 other evaluated classes are absent and score 0; car and person are things.
  EXPECT_DOUBLE_EQ(r.pq, (0.5 + 4.0 / 9.0 + 1.0) / 19.0);
  EXPECT_DOUBLE_EQ(r.sq, (0.75 + 2.0 / 3.0 + 1.0) / 19.0);
  EXPECT_DOUBLE_EQ(r.rq, (2.0 / 3.0 + 2.0 / 3.0 + 1.0) / 19.0);
  EXPECT_DOUBLE_EQ(r.pq_things, (4.0 / 9.0 + 1.0) / 8.0);
  EXPECT_DOUBLE_EQ(r.pq_stuff, 0.5 / 11.0);
  EXPECT_DOUBLE_EQ(r.miou, 3.0 / 19.0);
  EXPECT_DOUBLE_EQ(r.pq_dagger, (4.0 / 9.0 + 1.0 + 1.0) / 19.0);  // road's IoU for stuff
}

TEST(PanopticRawClasses, APredictionSplitIntoStaticAndMovingIdsIsTwoSegments) {
  // GT: one car 10|7<<16 of 400 points. Predicted: 300 as 10|7<<16, 100 as 252|7<<16 with the
  // same instance bits. Pred 10|7: 300 / 400 = 0.75, a TP; pred 252|7 (100 >= 50) is a FP.
  LabelPair s;
  s.add(300, kCar, 7, kCar, 7).add(100, kMovingCar, 7, kCar, 7);
  PanopticEvaluator e(kittiSchema());
  ASSERT_TRUE(e.addScan(s.gtLabels(), s.predLabels()).isOk());
  const PanopticScores r = e.results();  // find() points into it: keep it alive
  const ClassScores* car = r.find("car");
  ASSERT_NE(car, nullptr);
  EXPECT_EQ(car->tp, 1);
  EXPECT_EQ(car->fp, 1);
  EXPECT_EQ(car->fn, 0);
  EXPECT_DOUBLE_EQ(car->sq, 0.75);
  EXPECT_DOUBLE_EQ(car->pq, 0.75 / 1.5);
}

TEST(PanopticRawClasses, TheNaiveImplementationAgrees) {
  const LabelSchema schema = kittiSchema();
  const LabelPair scan = laneMarkingAndMovingScan();
  PanopticEvaluator e(schema);
  ASSERT_TRUE(e.addScan(scan.gtLabels(), scan.predLabels()).isOk());
  const auto naive = test::bruteForcePanoptic(schema, {scan.gtLabels()}, {scan.predLabels()}, 50);
  for (const ClassScores& c : e.results().classes) {
    EXPECT_EQ(c.tp, naive[c.learning_id].tp) << c.name;
    EXPECT_EQ(c.fp, naive[c.learning_id].fp) << c.name;
    EXPECT_EQ(c.fn, naive[c.learning_id].fn) << c.name;
    EXPECT_NEAR(c.pq, test::bruteForcePq(naive[c.learning_id]), 1e-15) << c.name;
  }
}

}  // namespace
}  // namespace lps

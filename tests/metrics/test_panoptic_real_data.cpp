// PanopticEvaluator on real SemanticKITTI ground truth (sequence 00) against perturbed copies
// whose effect is worked out by hand from the segment sizes.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "model/io/LabelFile.h"
#include "model/io/ResourcePaths.h"
#include "model/metrics/PanopticEvaluator.h"
#include "tests/metrics/BruteForcePanoptic.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

PanopticLabels loadGt(const std::string& frame) {
  auto labels =
      readLabelFile(test::sharedData("semantickitti/sequences/00/labels/" + frame + ".label"));
  EXPECT_TRUE(labels.isOk()) << (labels.isOk() ? "" : labels.message());
  return labels.isOk() ? *labels : PanopticLabels();
}

LabelSchema kittiSchema() {
  auto schema = LabelSchema::load(defaultSchemaPath());
  EXPECT_TRUE(schema.isOk()) << (schema.isOk() ? "" : schema.message());
  return *schema;
}

int learningIdOf(const LabelSchema& schema, const std::string& name) {
  for (int c : schema.evaluatedClasses()) {
    if (schema.learningName(c) == name) return c;
  }
  return -1;
}

// Points per instance id of one learning class, and all points of it.
struct ClassSegments {
  std::map<uint32_t, int64_t> sizes;
  int64_t points = 0;
};
ClassSegments segmentsOf(const LabelSchema& schema, const PanopticLabels& labels, int c) {
  ClassSegments out;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (schema.toLearning(labels.semantic(i)) != c) continue;
    ++out.sizes[labels.instance(i)];
    ++out.points;
  }
  return out;
}

TEST(PanopticEvaluatorRealData, GroundTruthAgainstItselfScoresOneForEveryPresentClass) {
  LPS_REQUIRE_SHARED_DATA();
  const LabelSchema schema = kittiSchema();
  PanopticEvaluator e(schema);
  for (const char* frame : {"000000", "000001", "000002"}) {
    const PanopticLabels gt = loadGt(frame);
    ASSERT_TRUE(e.addScan(gt, gt).isOk());
  }
  const PanopticScores r = e.results();
  int present = 0;
  for (const ClassScores& c : r.classes) {
    if (!c.present) {
      EXPECT_EQ(c.pq, 0.0) << c.name;
      continue;
    }
    ++present;
    EXPECT_EQ(c.pq, 1.0) << c.name;
    EXPECT_EQ(c.iou, 1.0) << c.name;
  }
  EXPECT_GE(present, 10);
  EXPECT_DOUBLE_EQ(r.pq, present / 19.0);
}

TEST(PanopticEvaluatorRealData, RelabelledAndMergedCarsChangeTheFiguresAsWorkedOut) {
  LPS_REQUIRE_SHARED_DATA();
  const LabelSchema schema = kittiSchema();
  const PanopticLabels gt = loadGt("000000");
  ASSERT_FALSE(gt.empty());
  const int car = learningIdOf(schema, "car");
  const int other_vehicle = learningIdOf(schema, "other-vehicle");
  ASSERT_GE(car, 0);
  ASSERT_GE(other_vehicle, 0);

  const ClassSegments cars = segmentsOf(schema, gt, car);
  const ClassSegments others = segmentsOf(schema, gt, other_vehicle);
  std::vector<std::pair<int64_t, uint32_t>> by_size;  // (points, instance), largest first
  for (const auto& [inst, n] : cars.sizes) by_size.push_back({n, inst});
  std::sort(by_size.rbegin(), by_size.rend());
  ASSERT_GE(by_size.size(), 3u);
  const auto [size_b, inst_b] = by_size[0];  // keeps its label and swallows C
  const auto [size_c, inst_c] = by_size[1];
  const auto [size_a, inst_a] = by_size[2];  // relabelled as other-vehicle
  ASSERT_GT(size_b, size_c);
  ASSERT_GE(size_a, 50);
  ASSERT_GE(size_c, 50);

  uint32_t fresh_instance = 0;
  for (std::size_t i = 0; i < gt.size(); ++i)
    fresh_instance = std::max(fresh_instance, gt.instance(i));
  ++fresh_instance;
  PanopticLabels pred = gt;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    if (schema.toLearning(gt.semantic(i)) != car) continue;
    if (gt.instance(i) == inst_a) pred.set(i, schema.toRaw(other_vehicle), fresh_instance);
    if (gt.instance(i) == inst_c) pred.set(i, schema.toRaw(car), inst_b);
  }

  PanopticEvaluator e(schema);
  ASSERT_TRUE(e.addScan(gt, pred).isOk());
  const PanopticScores r = e.results();

  // Car: A disappears (FN), C is absorbed by B: B still matches with IoU |B| / (|B| + |C|),
  // C is left unmatched (FN). Every other car matches with IoU 1.
  const int64_t n_cars = static_cast<int64_t>(cars.sizes.size());
  const double b_iou = static_cast<double>(size_b) / static_cast<double>(size_b + size_c);
  const ClassScores* c = r.find(car);
  EXPECT_EQ(c->tp, n_cars - 2);
  EXPECT_EQ(c->fn, 2);
  EXPECT_EQ(c->fp, 0);
  const double car_sq = ((n_cars - 3) + b_iou) / (n_cars - 2);
  const double car_rq = (n_cars - 2) / (n_cars - 2 + 0.5 * 2);
  EXPECT_NEAR(c->sq, car_sq, 1e-12);
  EXPECT_NEAR(c->rq, car_rq, 1e-12);
  EXPECT_NEAR(c->pq, car_sq * car_rq, 1e-12);
  // Semantically only A's points are lost to car.
  EXPECT_DOUBLE_EQ(c->iou, static_cast<double>(cars.points - size_a) / cars.points);

  // Other-vehicle: its own segments still match, A is a new unmatched prediction (FP).
  const int64_t n_others = static_cast<int64_t>(others.sizes.size());
  const ClassScores* o = r.find(other_vehicle);
  EXPECT_EQ(o->tp, n_others);
  EXPECT_EQ(o->fp, 1);
  EXPECT_EQ(o->fn, 0);
  EXPECT_DOUBLE_EQ(o->iou, static_cast<double>(others.points) / (others.points + size_a));
  EXPECT_NEAR(o->rq, n_others / (n_others + 0.5), 1e-12);

  // Everything else is untouched; the headline means follow from the per-class values.
  double pq_sum = 0.0, things_sum = 0.0, iou_sum = 0.0, dagger_sum = 0.0;
  for (const ClassScores& k : r.classes) {
    if (k.learning_id != car && k.learning_id != other_vehicle) {
      EXPECT_EQ(k.pq, k.present ? 1.0 : 0.0) << k.name;
    }
    pq_sum += k.pq;
    iou_sum += k.iou;
    if (k.thing) things_sum += k.pq;
    dagger_sum += k.thing ? k.pq : k.iou;
  }
  EXPECT_NEAR(r.pq, pq_sum / 19, 1e-12);
  EXPECT_NEAR(r.miou, iou_sum / 19, 1e-12);
  EXPECT_NEAR(r.pq_things, things_sum / 8, 1e-12);
  EXPECT_NEAR(r.pq_dagger, dagger_sum / 19, 1e-12);

  // And the naive implementation agrees on every class.
  const auto naive = test::bruteForcePanoptic(schema, {gt}, {pred}, 50);
  for (const ClassScores& k : r.classes) {
    EXPECT_EQ(k.tp, naive[k.learning_id].tp) << k.name;
    EXPECT_EQ(k.fp, naive[k.learning_id].fp) << k.name;
    EXPECT_EQ(k.fn, naive[k.learning_id].fn) << k.name;
    EXPECT_NEAR(k.pq, test::bruteForcePq(naive[k.learning_id]), 1e-12) << k.name;
  }
}

}  // namespace
}  // namespace lps

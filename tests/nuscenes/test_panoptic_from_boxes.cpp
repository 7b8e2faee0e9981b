// Panoptic ground truth from lidarseg and boxes on a hand-built scene, the box test against an
// independent corner/edge formulation, and the box JSON reader.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model/metrics/PanopticEvaluator.h"
#include "model/nuscenes/NuScenesSchema.h"
#include "model/nuscenes/ObjectBox.h"
#include "model/nuscenes/PanopticFromBoxes.h"

namespace lps {
namespace {

constexpr double kPi = 3.14159265358979323846;

LabelSchema nuScenesSchema() {
  auto schema = LabelSchema::load(nuScenesSchemaPath());
  EXPECT_TRUE(schema) << schema.message();
  return *schema;
}

ObjectBox makeBox(uint32_t cls, double x, double y, double z, double w, double l, double h,
                  double yaw = 0.0) {
  ObjectBox b;
  b.general_class = cls;
  b.center[0] = x;
  b.center[1] = y;
  b.center[2] = z;
  b.width = w;
  b.length = l;
  b.height = h;
  b.yaw = yaw;
  return b;
}

// The scene of the test, with the label each point must get (worked out by hand).
struct Scene {
  Scan scan;
  PanopticLabels lidarseg;
  PanopticLabels expected;
  void add(float x, float y, float z, uint32_t cls, uint32_t expected_cls,
           uint32_t expected_instance) {
    scan.points.push_back(LidarPoint{x, y, z, 0.f});
    lidarseg.values().push_back(PanopticLabels::compose(cls, 0));
    expected.values().push_back(PanopticLabels::compose(expected_cls, expected_instance));
  }
};

constexpr uint32_t kAnimal = 1, kAdult = 2, kCar = 17, kTruck = 23, kRoad = 24, kVeg = 30;

std::vector<ObjectBox> sceneBoxes() {
  return {
      makeBox(kCar, 10, 0, 0, 2, 4, 2),            // A: x 8..12, y -1..1, z -1..1
      makeBox(kAdult, 0, 5, 0, 1, 1, 2),           // B: only 5 points -> dropped
      makeBox(kCar, 0, -10, 0, 1, 6, 2, kPi / 4),  // C: rotated 45 degrees
      makeBox(kTruck, 10, 1.5, 0, 2, 4, 2),        // D: y 0.5..2.5, overlaps A in y 0.5..1
      makeBox(kAnimal, -20, 0, 0, 2, 2, 2),        // E: an ignored class, never an instance
  };
}

Scene buildScene(uint32_t c_instance, uint32_t d_instance) {
  Scene s;
  for (int k = 0; k < 16; ++k) s.add(8.5f + 0.2f * k, -0.5f, 0.f, kCar, kCar, 1);  // in A only
  s.add(12.f, -1.f, 1.f, kCar, kCar, 1);  // on A's corner: the surface counts as inside
  for (float x : {9.f, 10.f, 11.f}) s.add(x, 0.75f, 0.f, kCar, 0, 0);  // in A and D
  s.add(10.f, -0.5f, -0.9f, kRoad, kRoad, 0);  // road under the car: keeps its class
  s.add(10.5f, 0.f, 0.5f, kAdult, kAdult, 0);  // pedestrian inside the car box
  for (int k = 0; k < 5; ++k) s.add(0.f, 5.f, -0.8f + 0.4f * k, kAdult, kAdult, 0);  // B
  const double c = std::cos(kPi / 4), sn = std::sin(kPi / 4);
  for (int k = 0; k < 16; ++k) {  // along C's heading
    const double t = -2.25 + 0.3 * k;
    s.add(static_cast<float>(t * c), static_cast<float>(-10 + t * sn), 0.f, kCar, kCar, c_instance);
  }
  // 2 m along +x/-x from C's centre: inside C were it not rotated, outside as it is.
  s.add(2.f, -10.f, 0.f, kCar, kCar, 0);
  s.add(-2.f, -10.f, 0.f, kCar, kCar, 0);
  for (int k = 0; k < 15; ++k) {  // in D only: exactly 15 points
    s.add(8.5f + 0.2f * k, 2.f, 0.f, kTruck, kTruck, d_instance);
  }
  s.add(50.f, 50.f, 0.f, kVeg, kVeg, 0);
  for (int k = 0; k < 20; ++k) s.add(-20.f + 0.05f * k, 0.f, 0.f, kAnimal, kAnimal, 0);  // E
  return s;
}

TEST(PanopticFromBoxes, HandWorkedSceneWithTheDefaultMinimumOf15) {
  const LabelSchema schema = nuScenesSchema();
  const Scene s = buildScene(2, 3);
  auto r = panopticFromBoxes(s.scan, s.lidarseg, sceneBoxes(), schema);
  ASSERT_TRUE(r) << r.message();
  ASSERT_EQ(r->labels.size(), s.expected.size());
  for (std::size_t i = 0; i < s.expected.size(); ++i) {
    EXPECT_EQ(r->labels.semantic(i), s.expected.semantic(i)) << "point " << i;
    EXPECT_EQ(r->labels.instance(i), s.expected.instance(i)) << "point " << i;
  }
  EXPECT_EQ(r->instance_box, (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_EQ(r->points_in_several_boxes, 3u);
  EXPECT_EQ(r->points_with_other_class, 2u);
  EXPECT_EQ(r->dropped_instances, 1u);
}

TEST(PanopticFromBoxes, AnInstanceBelowTheMinimumKeepsItsClass) {
  const LabelSchema schema = nuScenesSchema();
  const Scene s = buildScene(2, 0);  // D's 15 truck points fall below 16
  auto r = panopticFromBoxes(s.scan, s.lidarseg, sceneBoxes(), schema,
                             PanopticFromBoxesOptions().minPoints(16));
  ASSERT_TRUE(r) << r.message();
  EXPECT_EQ(r->labels, s.expected);
  EXPECT_EQ(r->instance_box, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(r->dropped_instances, 2u);
}

TEST(PanopticFromBoxes, CountMismatchIsAnError) {
  const LabelSchema schema = nuScenesSchema();
  Scene s = buildScene(2, 3);
  s.lidarseg.values().pop_back();
  auto r = panopticFromBoxes(s.scan, s.lidarseg, sceneBoxes(), schema);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("lidarseg labels hold"), std::string::npos) << r.message();
}

// The box-built ground truth through the panoptic evaluator with nuScenes' 15-point minimum.
TEST(PanopticFromBoxes, EvaluatesWithTheNuScenesMinimumOf15) {
  const LabelSchema schema = nuScenesSchema();
  const Scene s = buildScene(2, 3);
  auto gt = panopticFromBoxes(s.scan, s.lidarseg, sceneBoxes(), schema);
  ASSERT_TRUE(gt) << gt.message();
  // Prediction: car 1's last 3 points (of 17) split off as instance 5; truck predicted exactly.
  PanopticLabels pred = gt->labels;
  for (std::size_t i = 13; i < 16; ++i) pred.set(i, kCar, 5);
  auto counts_for = [&](int min_points) {
    PanopticEvaluator evaluator(schema, PanopticEvaluatorOptions().minPoints(min_points));
    EXPECT_TRUE(evaluator.addScan(gt->labels, pred));
    return evaluator.results();
  };
  // Hand count, car (learning 4): GT segments car#1 (17 points), car#2 (16), car#0 (the two
  // points outside C); predicted car#1 (14, IoU 14/17 with GT car#1), car#2, car#0 and car#5
  // (3 points). Three TPs; car#5 is unmatched and below 15 points, so no FP.
  const auto strict = counts_for(15);
  const ClassScores* car = strict.find(4);
  ASSERT_NE(car, nullptr);
  EXPECT_EQ(car->tp, 3);
  EXPECT_EQ(car->fp, 0);
  EXPECT_EQ(car->fn, 0);
  EXPECT_DOUBLE_EQ(car->sq, (14.0 / 17.0 + 1.0 + 1.0) / 3.0);
  const ClassScores* truck = strict.find(10);
  ASSERT_NE(truck, nullptr);
  EXPECT_EQ(truck->tp, 1);
  EXPECT_DOUBLE_EQ(truck->pq, 1.0);
  // With a minimum of 1 the split-off piece is a false positive.
  const auto loose = counts_for(1);
  EXPECT_EQ(loose.find(4)->fp, 1);
}

// Independent inside test: a corner and the three edge vectors leaving it; a point is inside
// when its offset projects onto each edge within [0, |edge|^2].
bool insideByEdges(const ObjectBox& b, double px, double py, double pz) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double ex[3] = {b.length * c, b.length * s, 0};
  const double ey[3] = {-b.width * s, b.width * c, 0};
  const double ez[3] = {0, 0, b.height};
  double corner[3];
  for (int k = 0; k < 3; ++k) {
    corner[k] = b.center[k] - 0.5 * (ex[k] + ey[k] + ez[k]);
  }
  const double v[3] = {px - corner[0], py - corner[1], pz - corner[2]};
  for (const double* e : {ex, ey, ez}) {
    const double dot = v[0] * e[0] + v[1] * e[1] + v[2] * e[2];
    const double len2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
    if (dot < 0 || dot > len2) return false;
  }
  return true;
}

TEST(ObjectBox, ContainsAgreesWithAnEdgeProjectionTest) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-5, 5), size(0.3, 4), yaw(-kPi, kPi);
  int inside = 0, checked = 0;
  for (int b = 0; b < 200; ++b) {
    const ObjectBox box =
        makeBox(kCar, pos(rng), pos(rng), pos(rng) / 4, size(rng), size(rng), size(rng), yaw(rng));
    for (int p = 0; p < 200; ++p) {
      const LidarPoint pt{static_cast<float>(box.center[0] + pos(rng) / 2),
                          static_cast<float>(box.center[1] + pos(rng) / 2),
                          static_cast<float>(box.center[2] + pos(rng) / 4), 0.f};
      const bool expected = insideByEdges(box, pt.x, pt.y, pt.z);
      // Skip points within a hair of a face, where float rounding may go either way.
      ObjectBox grown = box, shrunk = box;
      grown.width += 1e-4, grown.length += 1e-4, grown.height += 1e-4;
      shrunk.width -= 1e-4, shrunk.length -= 1e-4, shrunk.height -= 1e-4;
      if (insideByEdges(grown, pt.x, pt.y, pt.z) != insideByEdges(shrunk, pt.x, pt.y, pt.z)) {
        continue;
      }
      EXPECT_EQ(box.contains(pt), expected) << "box " << b << " point " << p;
      inside += expected ? 1 : 0;
      ++checked;
    }
  }
  EXPECT_GT(checked, 39000);
  EXPECT_GT(inside, 2000);
  EXPECT_LT(inside, checked - 2000);
}

TEST(ObjectBox, ReadsTheDocumentedJson) {
  const LabelSchema schema = nuScenesSchema();
  const std::string json = R"([
    {"token": "abc", "class": 17, "center": [1, 2, 3], "size": [2, 4.5, 1.5], "yaw": 0.5},
    {"class": "human.pedestrian.adult", "center": [0, 0, 0], "size": [0.6, 0.7, 1.8]}
  ])";
  auto boxes = parseObjectBoxes(json, "boxes.json", schema);
  ASSERT_TRUE(boxes) << boxes.message();
  ASSERT_EQ(boxes->size(), 2u);
  const ObjectBox& a = (*boxes)[0];
  EXPECT_EQ(a.token, "abc");
  EXPECT_EQ(a.general_class, 17u);
  EXPECT_DOUBLE_EQ(a.center[2], 3.0);
  EXPECT_DOUBLE_EQ(a.width, 2.0);
  EXPECT_DOUBLE_EQ(a.length, 4.5);
  EXPECT_DOUBLE_EQ(a.height, 1.5);
  EXPECT_DOUBLE_EQ(a.yaw, 0.5);
  EXPECT_EQ((*boxes)[1].general_class, 2u);
  EXPECT_EQ((*boxes)[1].token, "");
  EXPECT_DOUBLE_EQ((*boxes)[1].yaw, 0.0);
  auto wrapped = parseObjectBoxes(R"({"boxes": [{"class": 23, "center": [0,0,0],
                                     "size": [1,1,1]}]})",
                                  "wrapped.json", schema);
  ASSERT_TRUE(wrapped) << wrapped.message();
  EXPECT_EQ(wrapped->size(), 1u);
}

TEST(ObjectBox, BadBoxesAreReportedWithFileAndIndex) {
  const LabelSchema schema = nuScenesSchema();
  const std::string ok = R"("center": [0, 0, 0], "size": [1, 1, 1])";
  struct Case {
    std::string json, reason;
  };
  const std::vector<Case> cases = {
      {"[{\"class\": \"spaceship\", " + ok + "}]", "box 0: unknown class 'spaceship'"},
      {"[{\"class\": 17, " + ok + "}, {\"class\": 40, " + ok + "}]",
       "box 1: class 40 is not a class"},
      {"[{\"class\": 17, \"center\": [0, 0], \"size\": [1, 1, 1]}]", "'center' must be a list"},
      {"[{\"center\": [0, 0, 0], \"size\": [1, 1, 1]}]", "missing 'class'"},
      {"[{\"class\": 17, \"center\": [0, 0, 0], \"size\": [1, -1, 1]}]", "must not be negative"},
      {"[{\"class\": 17, \"center\": [0, \"x\", 0], \"size\": [1, 1, 1]}]", "cannot read"},
      {"[{\"class\": 17,", "cannot read the boxes"},
      {"{\"class\": 17}", "expected a list of boxes"},
  };
  for (const auto& c : cases) {
    auto r = parseObjectBoxes(c.json, "b.json", schema);
    ASSERT_FALSE(r) << c.json;
    EXPECT_NE(r.message().find(c.reason), std::string::npos) << r.message();
    EXPECT_NE(r.message().find("b.json"), std::string::npos) << r.message();
  }
}

}  // namespace
}  // namespace lps

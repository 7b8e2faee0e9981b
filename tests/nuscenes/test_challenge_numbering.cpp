// Challenge-format renumbering: classes to challenge ids, instances 1..N per class per scene.

#include <gtest/gtest.h>

#include "model/nuscenes/ChallengeNumbering.h"
#include "model/nuscenes/NuScenesSchema.h"
#include "model/nuscenes/PanopticNpz.h"

namespace lps {
namespace {

LabelSchema nuScenesSchema() {
  auto schema = LabelSchema::load(nuScenesSchemaPath());
  EXPECT_TRUE(schema) << schema.message();
  return *schema;
}

PanopticLabels rawLabels(const std::vector<std::pair<uint32_t, uint32_t>>& points) {
  PanopticLabels labels(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    labels.set(i, points[i].first, points[i].second);
  }
  return labels;
}

std::vector<uint16_t> challengeValues(ChallengeNumbering& numbering, const PanopticLabels& raw) {
  auto converted = numbering.convertScan(raw);
  EXPECT_TRUE(converted) << converted.message();
  auto values = encodeNuScenesPanoptic(*converted);
  EXPECT_TRUE(values) << values.message();
  return *values;
}

TEST(ChallengeNumbering, RenumbersPerClassAcrossTheScansOfAScene) {
  ChallengeNumbering numbering(nuScenesSchema());
  // Raw predictions: (general class, predicted instance id).
  const auto scan1 = rawLabels({
      {17, 7},  // car #7      -> car (4), first car          -> 4001
      {17, 3},  // car #3      -> second car                  -> 4002
      {2, 7},   // adult #7    -> pedestrian (7), first       -> 7001 (ids are per class)
      {24, 0},  // driveable surface (11), stuff              -> 11000
      {24, 5},  // stuff with an instance id: instance dropped -> 11000
      {0, 0},   // noise: void                                -> 0
      {19, 4},  // ambulance: ignored class                   -> 0
      {15, 5},  // bus.bendy #5 -> bus (3), first bus         -> 3001
      {16, 5},  // bus.rigid #5 -> the same bus segment       -> 3001
      {17, 0},  // car without instance                       -> 4000
      {17, 7},  // car #7 again                               -> 4001
  });
  EXPECT_EQ(challengeValues(numbering, scan1),
            (std::vector<uint16_t>{4001, 4002, 7001, 11000, 11000, 0, 0, 3001, 3001, 4000, 4001}));
  const auto scan2 = rawLabels({{17, 3}, {17, 9}, {3, 1}, {30, 0}});
  // car #3 keeps its number in the next scan; car #9 is the scene's third car; child #1 the
  // second pedestrian; vegetation is 16.
  EXPECT_EQ(challengeValues(numbering, scan2), (std::vector<uint16_t>{4002, 4003, 7002, 16000}));
  numbering.startScene();
  EXPECT_EQ(challengeValues(numbering, rawLabels({{17, 9}, {17, 3}})),
            (std::vector<uint16_t>{4001, 4002}));
}

TEST(ChallengeNumbering, UnknownClassesAndTooManyInstancesAreErrors) {
  ChallengeNumbering numbering(nuScenesSchema());
  auto unknown = numbering.convertScan(rawLabels({{17, 1}, {40, 0}}));
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.message().find("point 1 has class 40"), std::string::npos) << unknown.message();
  numbering.startScene();
  std::vector<std::pair<uint32_t, uint32_t>> cars;
  for (uint32_t k = 1; k <= 999; ++k) cars.push_back({17, k});
  auto full = numbering.convertScan(rawLabels(cars));
  ASSERT_TRUE(full) << full.message();
  EXPECT_EQ(full->instance(998), 999u);
  auto more = numbering.convertScan(rawLabels({{17, 5}, {17, 1000}}));
  ASSERT_FALSE(more);
  EXPECT_NE(more.message().find("more than 999 instances"), std::string::npos) << more.message();
}

}  // namespace
}  // namespace lps

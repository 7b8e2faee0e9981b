// Each check of one scan on a clean hand-made scene with one planted problem: the problem is
// found with exactly the planted points, and nothing else is.

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include "model/workflow/ScanConsistency.h"
#include "tests/support/KittiSchema.h"
#include "tests/workflow/PlantedScans.h"

namespace lps {
namespace {

using test::PlantedScan;

std::vector<ConsistencyProblem> check(const PlantedScan& s, const ConsistencyOptions& o = {}) {
  return checkScanLabels(s.scan, s.labels, test::kittiSchema(), o, "00/000007");
}

std::vector<ConsistencyProblem> ofKind(const std::vector<ConsistencyProblem>& all,
                                       ProblemKind kind) {
  std::vector<ConsistencyProblem> out;
  std::copy_if(all.begin(), all.end(), std::back_inserter(out),
               [&](const auto& p) { return p.kind == kind; });
  return out;
}

std::string kinds(const std::vector<ConsistencyProblem>& all) {
  std::string s;
  for (const auto& p : all) s += std::string(problemKindName(p.kind)) + " (" + p.detail + "); ";
  return s;
}

TEST(ScanConsistency, TheCleanSceneHasNoProblems) {
  const auto found = check(test::cleanScene());
  EXPECT_TRUE(found.empty()) << kinds(found);
}

TEST(ScanConsistency, ThingPointsWithoutInstanceOnePerPiece) {
  PlantedScan s = test::cleanScene();
  const auto near = s.addGrid(10.f, 10.f, -1.5f, 3, 3, 2, 0.1f, test::kCarId);
  const auto far = s.addGrid(20.f, 10.f, -1.5f, 2, 2, 2, 0.1f, test::kMovingCarId);  // a thing
  const auto found = check(s);
  ASSERT_EQ(found.size(), 2u) << kinds(found);
  EXPECT_EQ(found[0].kind, ProblemKind::kThingWithoutInstance);
  EXPECT_EQ(found[0].points, near);
  EXPECT_EQ(found[0].semantic, test::kCarId);
  EXPECT_EQ(found[0].instance, 0u);
  EXPECT_EQ(found[0].scan, "00/000007");
  EXPECT_EQ(found[1].points, far);
  EXPECT_EQ(found[1].semantic, test::kMovingCarId);
}

TEST(ScanConsistency, StuffPointsWithInstance) {
  PlantedScan s = test::cleanScene();
  std::vector<uint32_t> patch = {41, 42, 43, 81, 82, 83};  // road rows 1-2, columns 1-3
  s.relabel(patch, PanopticLabels::compose(test::kRoadId, 5));
  const auto found = check(s);
  ASSERT_EQ(found.size(), 1u) << kinds(found);
  EXPECT_EQ(found[0].kind, ProblemKind::kStuffWithInstance);
  EXPECT_EQ(found[0].points, patch);
  EXPECT_EQ(found[0].instance, 5u);
  EXPECT_EQ(found[0].semantic, test::kRoadId);
}

TEST(ScanConsistency, InstanceOverSeveralClassesNamesTheMinorityPoints) {
  PlantedScan s = test::cleanScene();
  // Car 1 is points 1800..1859; the first 6 are the x = 0.5, y = 0.5 .. 0.6 corner.
  std::vector<uint32_t> minority;
  for (uint32_t p = 1800; p < 1806; ++p) minority.push_back(p);
  s.relabel(minority, PanopticLabels::compose(test::kMovingCarId, 1));
  const auto found = check(s);
  ASSERT_EQ(found.size(), 1u) << kinds(found);  // same id space: one instance, not split
  EXPECT_EQ(found[0].kind, ProblemKind::kInstanceMultipleClasses);
  EXPECT_EQ(found[0].points, minority);
  EXPECT_EQ(found[0].instance, 1u);
  EXPECT_EQ(found[0].semantic, test::kCarId);
  EXPECT_EQ(found[0].other_semantic, test::kMovingCarId);

  // Another space: the person part is also an instance of its own, and a small one.
  s.relabel(minority, PanopticLabels::compose(test::kPersonId, 1));
  const auto again = check(s);
  ASSERT_EQ(again.size(), 2u) << kinds(again);
  EXPECT_EQ(again[0].kind, ProblemKind::kInstanceMultipleClasses);
  EXPECT_EQ(again[1].kind, ProblemKind::kSmallInstance);
  EXPECT_EQ(again[1].semantic, test::kPersonId);
  EXPECT_EQ(again[1].points, minority);
}

TEST(ScanConsistency, InstanceInDistantPiecesReportsAllButTheLargest) {
  PlantedScan s = test::cleanScene();
  const uint32_t car1 = PanopticLabels::compose(test::kCarId, 1);
  const auto piece = s.addGrid(10.f, 0.f, -1.5f, 3, 2, 2, 0.1f, car1);
  const auto found = check(s);
  ASSERT_EQ(found.size(), 1u) << kinds(found);
  EXPECT_EQ(found[0].kind, ProblemKind::kInstanceSplit);
  EXPECT_EQ(found[0].points, piece);
  EXPECT_EQ(found[0].instance, 1u);
  EXPECT_EQ(found[0].semantic, test::kCarId);

  // A gap below the split distance (1.5 m) is one instance.
  PlantedScan close = test::cleanScene();
  close.addGrid(0.5f, -1.0f, -1.5f, 3, 2, 2, 0.1f, car1);  // 1.0 m from car 1
  EXPECT_TRUE(check(close).empty()) << kinds(check(close));
  EXPECT_EQ(check(close, ConsistencyOptions().splitDistance(0.5f)).size(), 1u);
}

TEST(ScanConsistency, SmallInstancesBelowTheMinimum) {
  PlantedScan s = test::cleanScene();
  const auto tiny =
      s.addGrid(10.f, 10.f, -1.5f, 2, 2, 2, 0.1f, PanopticLabels::compose(test::kPersonId, 3));
  const auto found = check(s);
  ASSERT_EQ(found.size(), 1u) << kinds(found);
  EXPECT_EQ(found[0].kind, ProblemKind::kSmallInstance);
  EXPECT_EQ(found[0].points, tiny);
  EXPECT_EQ(found[0].instance, 3u);
  EXPECT_TRUE(check(s, ConsistencyOptions().minInstancePoints(8)).empty());
}

TEST(ScanConsistency, IsolatedLabelledPointAmongOthers) {
  PlantedScan s = test::cleanScene();
  s.relabel({20 * 40 + 20}, PanopticLabels::compose(test::kVegetationId, 0));  // mid-road
  // A lone labelled point far from everything has no neighbours to disagree with.
  s.addPoint(30.f, 30.f, 0.f, PanopticLabels::compose(test::kBuildingId, 0));
  const auto found = check(s);
  ASSERT_EQ(found.size(), 1u) << kinds(found);
  EXPECT_EQ(found[0].kind, ProblemKind::kIsolatedPoints);
  EXPECT_EQ(found[0].points, std::vector<uint32_t>{820});
  EXPECT_EQ(found[0].semantic, test::kVegetationId);
}

// Brute force of the isolation rule: labelled (evaluated class), at least min neighbours within
// r, none of them with the same raw label.
std::set<uint32_t> bruteForceIsolated(const PlantedScan& s, const ConsistencyOptions& o) {
  std::set<uint32_t> out;
  const auto& schema = test::kittiSchema();
  for (uint32_t i = 0; i < s.labels.size(); ++i) {
    const int learning = schema.toLearning(s.labels.semantic(i));
    if (learning < 0 || schema.isIgnored(learning)) continue;
    uint32_t others = 0;
    bool same = false;
    for (uint32_t j = 0; j < s.labels.size(); ++j) {
      const LidarPoint &p = s.scan.points[i], &q = s.scan.points[j];
      const float dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
      if (j == i || dx * dx + dy * dy + dz * dz > o.isolation_radius * o.isolation_radius) continue;
      if (s.labels.raw(j) == s.labels.raw(i))
        same = true;
      else
        ++others;
    }
    if (!same && others >= o.isolation_min_neighbours) out.insert(i);
  }
  return out;
}

TEST(ScanConsistency, IsolatedPointsMatchBruteForceOnRandomClouds) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coord(0.f, 3.f);
  const std::vector<uint32_t> palette = {
      0, 40, 50, 70, PanopticLabels::compose(10, 1), PanopticLabels::compose(10, 2)};
  std::uniform_int_distribution<std::size_t> pick(0, palette.size() - 1);
  for (float radius : {0.2f, 0.4f}) {
    PlantedScan s;
    for (int i = 0; i < 500; ++i)
      s.addPoint(coord(rng), coord(rng), coord(rng), palette[pick(rng)]);
    const auto o = ConsistencyOptions().isolationRadius(radius).isolationMinNeighbours(2);
    std::set<uint32_t> found;
    for (const auto& p : ofKind(check(s, o), ProblemKind::kIsolatedPoints))
      found.insert(p.points.begin(), p.points.end());
    const auto expected = bruteForceIsolated(s, o);
    EXPECT_FALSE(expected.empty());
    EXPECT_EQ(found, expected) << "radius " << radius;
  }
}

TEST(ScanConsistency, UnlabelledShareAboveTheAllowedShare) {
  PlantedScan s = test::cleanScene();
  std::vector<uint32_t> strip(400);
  std::iota(strip.begin(), strip.end(), 0);  // road rows with x = 0 .. 0.9 m
  s.relabel(strip, 0);
  const auto found = check(s);
  ASSERT_EQ(found.size(), 1u) << kinds(found);
  EXPECT_EQ(found[0].kind, ProblemKind::kUnlabelledShare);
  EXPECT_EQ(found[0].points, strip);
  EXPECT_DOUBLE_EQ(found[0].share, 400.0 / 1920.0);
  EXPECT_TRUE(check(s, ConsistencyOptions().maxUnlabelledShare(0.25)).empty());
}

TEST(ScanConsistency, UnknownRawIdsOnePerId) {
  PlantedScan s = test::cleanScene();
  std::vector<uint32_t> patch = {41, 42, 81, 82};
  s.relabel(patch, 999);
  s.relabel({1000, 1001}, PanopticLabels::compose(77, 4));  // 77 is no SemanticKITTI id either
  const auto found = check(s);
  ASSERT_EQ(found.size(), 2u) << kinds(found);
  EXPECT_EQ(found[0].kind, ProblemKind::kUnknownLabel);
  EXPECT_EQ(found[0].semantic, 77u);
  EXPECT_EQ(found[0].points, (std::vector<uint32_t>{1000, 1001}));
  EXPECT_EQ(found[1].semantic, 999u);
  EXPECT_EQ(found[1].points, patch);
}

TEST(ScanConsistency, PointCountMismatchIsTheOnlyProblemThen) {
  PlantedScan s = test::cleanScene();
  s.labels.values().push_back(999);
  const auto found = check(s);
  ASSERT_EQ(found.size(), 1u) << kinds(found);
  EXPECT_EQ(found[0].kind, ProblemKind::kPointCountMismatch);
  EXPECT_TRUE(found[0].points.empty());
}

TEST(ScanConsistency, KindNamesRoundTrip) {
  std::set<std::string> names;
  for (ProblemKind k : allProblemKinds()) {
    names.insert(problemKindName(k));
    EXPECT_EQ(problemKindFromName(problemKindName(k)), k);
  }
  EXPECT_EQ(names,
            (std::set<std::string>{"thing_without_instance", "stuff_with_instance",
                                   "instance_multiple_classes", "instance_split", "small_instance",
                                   "isolated_points", "unlabelled_share", "point_count_mismatch",
                                   "unknown_label", "instance_class_change", "class_flicker"}));
  EXPECT_FALSE(problemKindFromName("flicker").has_value());
}

}  // namespace
}  // namespace lps

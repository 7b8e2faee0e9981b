// The minimum instance size (issue 19, item 12), on hand-placed points whose nearest neighbours
// are worked out by hand.

#include <gtest/gtest.h>

#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/SmallInstances.h"
#include "tests/annotation/AnnotationFixtures.h"

namespace lps {
namespace {

using test::L;
using test::TwentyPointScan;

// Car 1: 25 points at x = 0 .. 2.4; car 2: 25 points at x = 10 .. 12.4; car 3: x = 8, 8.1
// (1.9 m from car 2, 5.6 m from car 1); person 4: one point at x = 3 (no other person).
struct Scene {
  std::vector<LidarPoint> points;
  std::vector<uint32_t> labels;
  void add(float x, uint32_t label) {
    points.push_back(LidarPoint{x, 0.f, 0.f, 0.5f});
    labels.push_back(label);
  }
  Scene() {
    for (int k = 0; k < 25; ++k) add(0.1f * k, L(10, 1));
    for (int k = 0; k < 25; ++k) add(10.f + 0.1f * k, L(10, 2));
    add(8.f, L(10, 3));
    add(8.1f, L(10, 3));
    add(3.f, L(30, 4));
  }
};

TEST(SmallInstances, SmallPiecesJoinTheNearestInstanceOfTheirSpaceOrGo) {
  Scene s;
  const PanopticLabels labels(s.labels);
  const std::vector<InstanceRef> candidates = {{10, 1}, {10, 3}, {30, 4}};
  const auto joined = smallInstanceRelabels(s.points, labels, candidates, MinimumInstanceSize());
  // Car 1 has 25 >= 20 points and stays; car 3 joins car 2; the lone person has no instance of
  // its class to join and becomes unlabelled.
  const std::vector<std::pair<uint32_t, uint32_t>> expected_join = {
      {50, L(10, 2)}, {51, L(10, 2)}, {52, 0u}};
  EXPECT_EQ(joined, expected_join);
  const auto dropped = smallInstanceRelabels(
      s.points, labels, candidates, MinimumInstanceSize().smallPieces(SmallPieceRule::kUnlabel));
  const std::vector<std::pair<uint32_t, uint32_t>> expected_drop = {{50, 0u}, {51, 0u}, {52, 0u}};
  EXPECT_EQ(dropped, expected_drop);
  // With a minimum of 30 cars 1 and 3 are small; they never join each other, only car 2 (not a
  // candidate) or, once car 2 is a candidate too, the 31-point moving car far away (252 shares
  // the car space).
  Scene m;
  for (int k = 0; k < 31; ++k) m.add(100.f + 0.1f * k, L(252, 7));
  const PanopticLabels moving(m.labels);
  const auto to_car2 = smallInstanceRelabels(m.points, moving, {{10, 1}, {10, 3}},
                                             MinimumInstanceSize().minPoints(30));
  ASSERT_EQ(to_car2.size(), 27u);
  for (const auto& [p, label] : to_car2) EXPECT_EQ(label, L(10, 2)) << "point " << p;
  const auto far = smallInstanceRelabels(m.points, moving, {{10, 1}, {10, 2}, {10, 3}},
                                         MinimumInstanceSize().minPoints(30));
  ASSERT_EQ(far.size(), 52u);
  for (const auto& [p, label] : far) EXPECT_EQ(label, L(252, 7)) << "point " << p;
  // Instances outside the candidates are never touched, and 0 keeps every piece.
  EXPECT_TRUE(smallInstanceRelabels(s.points, labels, {{10, 2}}, MinimumInstanceSize()).empty());
  EXPECT_TRUE(
      smallInstanceRelabels(s.points, labels, candidates, MinimumInstanceSize().minPoints(0))
          .empty());
}

TEST(SmallInstances, SplitByGapsDropsOrRejoinsPartsBelowTheMinimum) {
  // Car 1 = {5, 6, 7} at x = 10 .. 10.4 and {8, 9} at x = 20, 20.2: at 1 m the 2-point part is
  // below a minimum of 3.
  auto dropped = TwentyPointScan::document();
  auto ids = dropped.splitInstanceByConnectivity(
      InstanceRef{10, 1}, 1.0f,
      MinimumInstanceSize().minPoints(3).smallPieces(SmallPieceRule::kUnlabel));
  ASSERT_TRUE(ids) << ids.message();
  EXPECT_TRUE(ids->empty());
  EXPECT_EQ(dropped.labels().values(),
            test::withChanges(TwentyPointScan::labels(), {{8, L(0, 0)}, {9, L(0, 0)}}));
  // Joining: the nearest car-space instance of x = 20 is car 1's own big part (9.6 m, car 2 is
  // 9.8 m): nothing changes and nothing is recorded.
  auto joined = TwentyPointScan::document();
  ids = joined.splitInstanceByConnectivity(InstanceRef{10, 1}, 1.0f,
                                           MinimumInstanceSize().minPoints(3));
  ASSERT_TRUE(ids);
  EXPECT_TRUE(ids->empty());
  EXPECT_EQ(joined.labels().values(), TwentyPointScan::labels());
  EXPECT_FALSE(joined.canUndo());
}

}  // namespace
}  // namespace lps

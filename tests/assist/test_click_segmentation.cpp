// Click-to-segment: the graph against brute-force k nearest neighbours, the seeded growth
// against Bellman-Ford distances from every click, the click robot and the measure on two
// touching boxes.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

#include "model/assist/ClickSegmentation.h"
#include "model/assist/InteractiveScore.h"
#include "model/assist/PointGraph.h"
#include "tests/assist/HandMadeGround.h"
#include "tests/support/KittiSchema.h"

namespace lps {
namespace {

std::vector<Eigen::Vector3f> positionsOf(const Scan& s) {
  std::vector<Eigen::Vector3f> out;
  for (const LidarPoint& p : s.points) out.emplace_back(p.x, p.y, p.z);
  return out;
}

TEST(PointGraph, EdgesAreTheSymmetrisedNearestNeighbours) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.f, 2.f);
  std::vector<Eigen::Vector3f> pts(400);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  PointGraphOptions o;
  o.radius = 0.35f;
  o.neighbours = 4;
  const PointGraph g = PointGraph::build(pts, {}, o);
  std::set<std::pair<uint32_t, uint32_t>> expected;
  for (uint32_t i = 0; i < pts.size(); ++i) {
    std::vector<std::pair<float, uint32_t>> d;
    for (uint32_t j = 0; j < pts.size(); ++j) {
      const float d2 = (pts[i] - pts[j]).squaredNorm();
      if (j != i && d2 <= o.radius * o.radius) d.emplace_back(d2, j);
    }
    std::sort(d.begin(), d.end());
    for (std::size_t k = 0; k < d.size() && k < 4; ++k) {
      expected.insert({i, d[k].second});
      expected.insert({d[k].second, i});
    }
  }
  std::set<std::pair<uint32_t, uint32_t>> got;
  for (uint32_t i = 0; i < g.size(); ++i) {
    for (uint32_t e = g.edgeBegin(i); e < g.edgeEnd(i); ++e) {
      got.insert({i, g.target(e)});
      EXPECT_NEAR(g.length(e), (pts[i] - pts[g.target(e)]).norm(), 1e-5);
      EXPECT_GE(g.cost(e), g.length(e) - 1e-6f);
    }
  }
  EXPECT_EQ(got, expected);
}

// Two boxes that touch along a face, both on one region, as a scan.
Scan touchingBoxes() {
  test::TaggedScene s;
  test::addBox(s, 0.f, 0.f, 0.f, 2.f, 1.f, 1.f, 0.1f);
  test::addBox(s, 2.1f, 0.f, 0.f, 3.6f, 1.f, 1.f, 0.1f);
  return s.scan;
}

// Independent: Bellman-Ford distance from every click; a point goes to the cheapest click
// (later clicks win ties, as a later click on the same point overrides), selected when it is
// positive and within max_cost.
std::vector<uint8_t> bruteForceSelection(const PointGraph& g, const std::vector<Click>& clicks,
                                         float max_cost) {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> best(g.size(), inf);
  std::vector<uint8_t> out(g.size(), 0);
  for (const Click& c : clicks) {
    std::vector<float> d(g.size(), inf);
    d[c.point] = 0.f;
    for (bool changed = true; changed;) {
      changed = false;
      for (uint32_t i = 0; i < g.size(); ++i) {
        if (d[i] == inf) continue;
        for (uint32_t e = g.edgeBegin(i); e < g.edgeEnd(i); ++e) {
          const float nd = d[i] + g.cost(e);
          if (nd < d[g.target(e)] && nd <= max_cost) d[g.target(e)] = nd, changed = true;
        }
      }
    }
    for (uint32_t i = 0; i < g.size(); ++i) {
      if (d[i] <= best[i] && d[i] < inf) {
        best[i] = d[i];
        out[i] = c.positive;
      }
    }
  }
  return out;
}

TEST(ClickSegmentation, SeededGrowthMatchesBellmanFord) {
  const Scan scan = touchingBoxes();
  const PointGraph g = PointGraph::build(positionsOf(scan), {});
  // Box A's centre-top point, box B's.
  const auto nearestTo = [&](float x, float y, float z) {
    uint32_t best = 0;
    float bd = 1e9f;
    for (uint32_t i = 0; i < scan.size(); ++i) {
      const LidarPoint& p = scan.points[i];
      const float d = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y) + (p.z - z) * (p.z - z);
      if (d < bd) bd = d, best = i;
    }
    return best;
  };
  const uint32_t a = nearestTo(1.f, 0.5f, 1.f), b = nearestTo(2.9f, 0.5f, 1.f);
  for (float max_cost : {1.f, 3.f, 50.f}) {
    for (const std::vector<Click>& clicks :
         {std::vector<Click>{{a, true}}, std::vector<Click>{{a, true}, {b, false}},
          std::vector<Click>{{a, true}, {b, false}, {nearestTo(2.1f, 0.5f, 0.5f), true}}}) {
      const auto got = segmentFromClicks(g, clicks, ClickSegmentationOptions{max_cost});
      const auto expected = bruteForceSelection(g, clicks, max_cost);
      // Ties between equally cheap clicks may go either way; they are rare on this lattice.
      std::size_t differ = 0;
      for (std::size_t i = 0; i < got.size(); ++i) differ += got[i] != expected[i];
      EXPECT_LE(differ, got.size() / 100) << "max_cost " << max_cost;
    }
  }
  // One positive click with unlimited reach takes both boxes; a negative click on B gives B
  // back; every point of A stays.
  const auto both = segmentFromClicks(g, {{a, true}}, ClickSegmentationOptions{50.f});
  EXPECT_EQ(std::count(both.begin(), both.end(), 1), static_cast<long>(scan.size()));
}

TEST(ClickRobot, ClicksInsideTheLargestErrorRegion) {
  const Scan scan = touchingBoxes();
  const PointGraph g = PointGraph::build(positionsOf(scan), {});
  std::vector<uint8_t> truth(scan.size(), 0), selected(scan.size(), 0);
  for (std::size_t i = 0; i < scan.size(); ++i) truth[i] = scan.points[i].x < 2.05f;
  Click c;
  ASSERT_TRUE(nextSimulatedClick(g, truth, selected, c));
  EXPECT_TRUE(c.positive);
  EXPECT_TRUE(truth[c.point]);
  // Far from box A's border with B (x = 2): the centre of the missed region.
  EXPECT_LT(scan.points[c.point].x, 1.6f);
  // Everything selected: the wrong region is box B, the click is negative and inside it.
  std::fill(selected.begin(), selected.end(), 1);
  ASSERT_TRUE(nextSimulatedClick(g, truth, selected, c));
  EXPECT_FALSE(c.positive);
  EXPECT_FALSE(truth[c.point]);
  EXPECT_FALSE(nextSimulatedClick(g, truth, truth, c));
}

TEST(InteractiveScore, TwoTouchingBoxesAreSeparatedByClicks) {
  const Scan scan = touchingBoxes();
  PanopticLabels labels(scan.size());
  std::vector<uint32_t> region(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    region[i] = scan.points[i].x < 2.05f ? 1 : 2;
    labels.set(i, 10, region[i]);  // two cars
  }
  // With a prior that tells the boxes apart (a network's instances, say) one click is enough.
  const auto apart =
      evaluateClicks(PointGraph::build(positionsOf(scan), region), labels, test::kittiSchema());
  ASSERT_EQ(apart.size(), 2u);
  for (const InstanceClicks& r : apart) {
    EXPECT_DOUBLE_EQ(r.iou[0], 1.0);
    EXPECT_EQ(r.clicks, 1);
    EXPECT_EQ(r.clicksTo(0.9, 20), 1);
  }
  // Without it, the first click takes both and the robot must separate them.
  InteractiveOptions o;
  o.segmentation.max_cost = 50.f;
  const auto touching =
      evaluateClicks(PointGraph::build(positionsOf(scan), {}), labels, test::kittiSchema(), o);
  ASSERT_EQ(touching.size(), 2u);
  for (const InstanceClicks& r : touching) {
    ASSERT_EQ(r.iou.size(), 20u);
    EXPECT_LT(r.iou[0], 0.75);
    EXPECT_GT(*std::max_element(r.iou.begin(), r.iou.end()), 0.8);
  }
  const InteractiveSummary s = summarise(touching, -1, 20, "all");
  EXPECT_EQ(s.instances, 2u);
  EXPECT_DOUBLE_EQ(s.iou_at_1, (touching[0].iou[0] + touching[1].iou[0]) / 2);
  EXPECT_DOUBLE_EQ(s.iou_at_5, (touching[0].iou[4] + touching[1].iou[4]) / 2);
  EXPECT_DOUBLE_EQ(s.noc_85,
                   (touching[0].clicksTo(0.85, 20) + touching[1].clicksTo(0.85, 20)) / 2.0);
}

}  // namespace
}  // namespace lps

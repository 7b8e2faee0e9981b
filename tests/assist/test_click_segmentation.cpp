// Click-to-segment: the graph against brute-force k nearest neighbours, the seeded growth
// against Bellman-Ford costs from every click (plain and to the fourth power), a negative click
// near the border of two touching boxes, the click robot and the measure on two touching boxes, and
// the ground prior (ClickGroundPrior.h) on a box standing on the ground.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "model/assist/ClickGroundPrior.h"
#include "model/assist/ClickSegmentation.h"
#include "model/assist/GroundSegmentation.h"
#include "model/assist/InteractiveScore.h"
#include "model/assist/PointGraph.h"
#include "model/assist/ScanPointGraph.h"
#include "tests/assist/BeamScene.h"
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

// Bellman-Ford costs from one point over the points where `within` is set (all when empty),
// each edge weighing its cost to `power`, up to `max_cost`.
std::vector<float> bellmanFord(const PointGraph& g, uint32_t from, float power, float max_cost,
                               const std::vector<uint8_t>& within) {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> d(g.size(), inf);
  d[from] = 0.f;
  for (bool changed = true; changed;) {
    changed = false;
    for (uint32_t i = 0; i < g.size(); ++i) {
      if (d[i] == inf) continue;
      for (uint32_t e = g.edgeBegin(i); e < g.edgeEnd(i); ++e) {
        const uint32_t j = g.target(e);
        const float nd = d[i] + std::pow(g.cost(e), power);
        if (nd < d[j] && nd <= max_cost && (within.empty() || within[j])) d[j] = nd, changed = true;
      }
    }
  }
  return d;
}

// Independent: a click reaches the points within max_cost of it by Bellman-Ford geodesic cost;
// within the clicks' reach a point goes to the click with the cheapest Bellman-Ford cost by
// edge costs to `power` (later clicks win ties, as a later click on the same point overrides),
// and is selected when that click is positive and a positive click reaches it.
std::vector<uint8_t> bruteForceSelection(const PointGraph& g, const std::vector<Click>& clicks,
                                         float max_cost, float power) {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<uint8_t> in_reach(g.size(), 0), any_reach(g.size(), 0), out(g.size(), 0);
  for (const Click& c : clicks) {
    const std::vector<float> d = bellmanFord(g, c.point, 1.f, max_cost, {});
    for (uint32_t i = 0; i < g.size(); ++i) {
      in_reach[i] |= c.positive && d[i] <= max_cost;
      any_reach[i] |= d[i] <= max_cost;
    }
  }
  std::vector<float> best(g.size(), inf);
  for (const Click& c : clicks) {
    const std::vector<float> d = bellmanFord(g, c.point, power, inf, any_reach);
    for (uint32_t i = 0; i < g.size(); ++i) {
      if (d[i] <= best[i] && d[i] < inf) {
        best[i] = d[i];
        out[i] = c.positive && in_reach[i];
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
      for (float power : {1.f, 4.f}) {
        const auto got = segmentFromClicks(g, clicks, ClickSegmentationOptions{max_cost, power});
        const auto expected = bruteForceSelection(g, clicks, max_cost, power);
        // Ties between equally cheap clicks may go either way; they are rare on this lattice.
        std::size_t differ = 0;
        for (std::size_t i = 0; i < got.size(); ++i) differ += got[i] != expected[i];
        EXPECT_LE(differ, got.size() / 100) << "max_cost " << max_cost << " power " << power;
      }
    }
  }
  // One positive click with unlimited reach takes both boxes; a negative click on B gives B
  // back; every point of A stays.
  const auto both = segmentFromClicks(g, {{a, true}}, ClickSegmentationOptions{50.f});
  EXPECT_EQ(std::count(both.begin(), both.end(), 1), static_cast<long>(scan.size()));
}

TEST(ClickSegmentation, ANegativeClickNearTheBorderLeavesTheOtherBoxSelected) {
  // Two touching boxes that the prior tells apart only weakly (a network's classes, say, or the
  // ground's uncertain strip): crossing costs 0.3 m, so one positive click on box A takes box B
  // as well. The negative click on B's top just past the border (0.3 m into B, A's positive
  // click 1 m away on A's top) must give B back and leave all of A selected.
  const Scan scan = touchingBoxes();
  std::vector<uint32_t> region(scan.size());
  std::size_t in_a = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    region[i] = scan.points[i].x < 2.05f ? 1 : 2;
    in_a += region[i] == 1;
  }
  PointGraphOptions weak;
  weak.region_penalty = 0.3f;
  const PointGraph g = PointGraph::build(positionsOf(scan), region, weak);
  const auto nearestTo = [&](float x, float y, float z) {
    uint32_t best = 0;
    for (uint32_t i = 1; i < scan.size(); ++i) {
      const auto d = [&](uint32_t k) {
        const LidarPoint& p = scan.points[k];
        return (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y) + (p.z - z) * (p.z - z);
      };
      if (d(i) < d(best)) best = i;
    }
    return best;
  };
  const Click a{nearestTo(1.f, 0.5f, 1.f), true}, b{nearestTo(2.4f, 0.5f, 1.f), false};
  const auto count = [&](const std::vector<uint8_t>& selected, uint32_t r) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < selected.size(); ++i) n += selected[i] && region[i] == r;
    return n;
  };
  const ClickSegmentationOptions options;
  const auto first = segmentFromClicks(g, {a}, options);
  EXPECT_EQ(count(first, 1), in_a);
  ASSERT_GT(count(first, 2), 100u);
  const auto second = segmentFromClicks(g, {a, b}, options);
  EXPECT_EQ(count(second, 1), in_a);
  EXPECT_EQ(count(second, 2), 0u);
  // By plain geodesic cost (power 1) the same negative click takes back the end of A that is
  // nearer to it than to A's click: the failure this guards against.
  ClickSegmentationOptions plain;
  plain.boundary_power = 1.f;
  EXPECT_LT(count(segmentFromClicks(g, {a, b}, plain), 1), in_a - 100);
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

// A box (a car's body) standing on a flat ground, as the click graph's prior sees it after the
// ground's upright step: the ground 1, the box 0, and the strip of ground right in front of the
// box's sides, which the upright step takes out (the box stands straight above it), 2. By
// construction the answer is the box: every point of it, bottom row included, and no ground.
struct BoxOnGround {
  std::vector<Eigen::Vector3f> points;
  std::vector<uint32_t> region;
  std::vector<uint8_t> box, strip;
};

BoxOnGround boxOnGround() {
  BoxOnGround s;
  const auto add = [&](float x, float y, float z, uint32_t region, bool box) {
    s.points.emplace_back(x, y, z);
    s.region.push_back(region);
    s.box.push_back(box);
    s.strip.push_back(region == 2);
  };
  const float x0 = 0.f, x1 = 2.f, y0 = 0.f, y1 = 1.f;  // the box's footprint
  for (int i = -25; i <= 45; ++i) {
    for (int j = -25; j <= 35; ++j) {
      const float x = 0.1f * i + 0.05f, y = 0.1f * j + 0.05f;
      if (x > x0 && x < x1 && y > y0 && y < y1) continue;  // under the box: not seen
      const float gap = std::max({x0 - x, x - x1, y0 - y, y - y1});
      add(x, y, 0.f, gap < 0.15f ? 2 : 1, false);
    }
  }
  test::TaggedScene box;
  test::addBox(box, x0, y0, 0.05f, x1, y1, 1.2f, 0.1f);
  for (const LidarPoint& p : box.scan.points) add(p.x, p.y, p.z, 0, true);
  return s;
}

// The click robot's clicks on the box, up to `clicks`; the selection after each.
std::vector<std::vector<uint8_t>> robotOnTheBox(const PointGraph& g, const BoxOnGround& s,
                                                int clicks) {
  std::vector<std::vector<uint8_t>> out;
  std::vector<Click> made;
  std::vector<uint8_t> selected(g.size(), 0);
  for (int k = 0; k < clicks; ++k) {
    Click c;
    if (!nextSimulatedClick(g, s.box, selected, c)) break;
    made.push_back(c);
    selected = segmentFromClicks(g, made);
    out.push_back(selected);
  }
  return out;
}

std::size_t boxMissed(const BoxOnGround& s, const std::vector<uint8_t>& selected) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < selected.size(); ++i) n += s.box[i] && !selected[i];
  return n;
}

std::size_t groundTaken(const BoxOnGround& s, const std::vector<uint8_t>& selected) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < selected.size(); ++i) n += !s.box[i] && selected[i];
  return n;
}

TEST(ClickGroundPrior, AnObjectOnTheGroundIsSelectedExactlyAndKeepsItsBottom) {
  const BoxOnGround s = boxOnGround();
  ASSERT_GT(std::count(s.strip.begin(), s.strip.end(), 1), 50);
  // The strip uncertain, as ClickGroundPrior marks it: the first click takes the whole box and
  // may take some of the strip (entering it costs half a click's reach, and the click sits on
  // the box's top, a metre from its foot), never the ground beyond; the robot's negative click on
  // that strip gives it back and leaves the box whole, so two clicks give exactly the box.
  const PointGraph soft = PointGraph::build(s.points, s.region, {}, s.strip);
  const auto with_prior = robotOnTheBox(soft, s, 5);
  ASSERT_EQ(with_prior.size(), 2u);
  EXPECT_EQ(boxMissed(s, with_prior[0]), 0u);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (with_prior[0][i] && !s.box[i]) {
      EXPECT_TRUE(s.strip[i]) << "ground beyond the strip";
    }
  }
  EXPECT_EQ(boxMissed(s, with_prior[1]), 0u);
  EXPECT_EQ(groundTaken(s, with_prior[1]), 0u);
  // The strip as plain "not ground" (the box's region): the first click takes it with the box,
  // and the robot's negative click on it, at the box's foot, takes the box's bottom back.
  std::vector<uint32_t> hard = s.region;
  for (uint32_t& r : hard) r = r == 2 ? 0 : r;
  const auto without = robotOnTheBox(PointGraph::build(s.points, hard), s, 2);
  ASSERT_EQ(without.size(), 2u);
  EXPECT_EQ(boxMissed(s, without[0]), 0u);
  EXPECT_GT(groundTaken(s, without[0]), 50u);
  EXPECT_GT(boxMissed(s, without[1]), 20u);
}

TEST(ClickGroundPrior, TheUncertainRegionIsWhatTheUprightStepTookOut) {
  // Ray-cast: a wall and a car body on the tilted ground with a curb (tests/assist/BeamScene.h).
  test::BeamScene s;
  s.top_degrees = -2.f;
  s.max_range = 60.f;
  s.azimuths = 2048;
  const float wall = s.groundHeight(10.f, 0.f), car = s.groundHeight(-15.f, 0.f);
  s.boxes.push_back({10.f, -3.f, wall - 0.5f, 10.3f, 3.f, wall + 2.f});
  s.boxes.push_back({-17.f, -1.f, car + 0.25f, -15.f, 1.f, car + 1.5f});
  const Scan scan = test::scanOf(test::castBeams(s), false);
  const GroundSegmentation ground = segmentGround(scan);
  const ClickGroundPrior prior = clickGroundPrior(ground);
  // Independent: the ground before the upright step (it and the column step after it off)
  // against the ground with the upright step alone.
  const auto before =
      segmentGround(scan, GroundSegmentationOptions().uprightLeanDegrees(0.f).footCell(0.f));
  const auto after = segmentGround(scan, GroundSegmentationOptions().footCell(0.f));
  std::size_t uncertain = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const bool cleared = before.is_ground[i] && !after.is_ground[i];
    ASSERT_EQ(prior.uncertain[i], cleared ? 1 : 0) << i;
    EXPECT_EQ(prior.region[i], cleared ? 2u : ground.is_ground[i]) << i;
    uncertain += cleared;
  }
  EXPECT_GE(uncertain, 20u);  // the feet of the wall at least
  // The scan's click graph crosses into the uncertain region at the lower cost, elsewhere
  // between regions at the full one (costs are length x (1 + 2 bend) <= 3 length, + penalty).
  const PointGraph g = scanPointGraph(scan);
  const PointGraphOptions o;
  for (uint32_t i = 0; i < g.size(); ++i) {
    for (uint32_t e = g.edgeBegin(i); e < g.edgeEnd(i); ++e) {
      const uint32_t j = g.target(e);
      if (prior.region[i] == prior.region[j]) continue;
      const float penalty =
          prior.uncertain[i] || prior.uncertain[j] ? o.uncertain_penalty : o.region_penalty;
      ASSERT_GE(g.cost(e), g.length(e) + penalty - 1e-4f);
      ASSERT_LE(g.cost(e), 3 * g.length(e) + penalty + 1e-4f);
    }
  }
  // Without the upright step nothing is uncertain and the regions are the ground flag.
  const auto off =
      clickGroundPrior(segmentGround(scan, GroundSegmentationOptions().uprightLeanDegrees(0.f)));
  EXPECT_EQ(std::count(off.uncertain.begin(), off.uncertain.end(), 1), 0);
}

}  // namespace
}  // namespace lps

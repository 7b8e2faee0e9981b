// The ground's steps along the beams (VerticalFeet.h, BeamGroundGrowth.h) on ray-cast hand-made
// scenes, checked against the beam geometry known by construction.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "model/assist/BeamGroundGrowth.h"
#include "model/assist/BeamNeighbours.h"
#include "model/assist/VerticalFeet.h"
#include "tests/assist/BeamScene.h"

namespace lps {
namespace {

// A wall 10 m ahead on the tilted ground, 2.5 m high, and a sidewalk beyond a curb at y = 6.
test::BeamScene wallScene() {
  test::BeamScene s;
  s.top_degrees = -2.f;  // every beam meets the ground: the unfolded rows stay apart
  s.max_range = 150.f;
  s.azimuths = 2048;  // one azimuth per image column
  const float foot = s.groundHeight(10.f, 0.f);
  s.boxes.push_back({10.f, -3.f, foot - 0.5f, 10.3f, 3.f, foot + 2.f});
  return s;
}

// What a plane band takes in: the ground, and the wall's points up to 12.5 cm above it.
std::vector<uint8_t> bandMask(const test::BeamScene& s, const std::vector<test::BeamHit>& hits) {
  std::vector<uint8_t> mask(hits.size(), 0);
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const LidarPoint& p = hits[i].point;
    mask[i] = hits[i].box < 0 || p.z - s.groundHeight(p.x, p.y) < 0.125f;
  }
  return mask;
}

std::size_t differences(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  std::size_t n = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) n += a[i] != b[i];
  return n;
}

float horizontal(const LidarPoint& p) { return std::sqrt(p.x * p.x + p.y * p.y); }

// The rule written over the known beams and azimuths, top beam first: a ground point is cleared
// when the beam above, at the same or a neighbouring azimuth, holds a point that rises at least
// 2 cm and no further out or in than tan(20 degrees) times the rise, and is not ground; unless
// climbing such steps reaches a ground point before 0.25 m above it (a curb's riser).
std::vector<uint8_t> byTheBeams(const std::vector<test::BeamHit>& hits, std::vector<uint8_t> mask,
                                int azimuths) {
  std::map<std::pair<int, int>, std::size_t> at;
  for (std::size_t i = 0; i < hits.size(); ++i) at[{hits[i].beam, hits[i].azimuth}] = i;
  const float lean = std::tan(20.f * 3.14159265f / 180.f);
  const auto above = [&](std::size_t i, bool off_ground) -> long {
    for (int da = -1; da <= 1; ++da) {
      const auto it = at.find({hits[i].beam - 1, (hits[i].azimuth + da + azimuths) % azimuths});
      if (it == at.end() || (off_ground && mask[it->second])) continue;
      const LidarPoint &p = hits[i].point, &q = hits[it->second].point;
      const float rise = q.z - p.z;
      if (rise >= 0.02f && std::abs(horizontal(q) - horizontal(p)) <= lean * rise) {
        return static_cast<long>(it->second);
      }
    }
    return -1;
  };
  std::vector<std::size_t> order(hits.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return hits[a].beam < hits[b].beam; });
  for (std::size_t i : order) {
    if (!mask[i]) continue;
    long j = above(i, true);
    bool curb = false;
    while (j >= 0 && hits[j].point.z - hits[i].point.z < 0.25f) {
      j = above(static_cast<std::size_t>(j), false);
      if (j >= 0 && mask[j]) curb = true;
      if (curb) break;
    }
    if (j >= 0 && !curb) mask[i] = 0;
  }
  return mask;
}

TEST(VerticalFeet, ClearsAWallFootOnATiltedPlaneWithACurbAndNothingAwayFromIt) {
  const test::BeamScene s = wallScene();
  const std::vector<test::BeamHit> hits = test::castBeams(s);
  const std::vector<uint8_t> band = bandMask(s, hits);
  std::vector<uint8_t> mask = band;
  const Scan scan = test::scanOf(hits, true);
  const std::size_t cleared = clearVerticalFeet(scan, BeamNeighbours(scan), mask);
  EXPECT_EQ(differences(mask, byTheBeams(hits, band, s.azimuths)), 0u);

  std::size_t feet = 0, ground_cleared = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (!band[i]) continue;
    if (hits[i].box == 0) {
      ++feet;
      EXPECT_EQ(mask[i], 0) << "wall foot kept at z " << hits[i].point.z;
    } else if (!mask[i]) {
      ++ground_cleared;
      // Only a ground point right at the wall's face can have the wall straight above it.
      EXPECT_GT(hits[i].point.x, 9.8f) << hits[i].point.y;
      EXPECT_LT(std::abs(hits[i].point.y), 3.2f);
    }
  }
  EXPECT_GE(feet, 20u);  // the band took in the wall's lowest rows
  EXPECT_EQ(cleared, feet + ground_cleared);
  EXPECT_LE(ground_cleared, feet / 4);
}

TEST(VerticalFeet, FindsTheBeamsFromTheFileOrderAsFromLaserIndices) {
  const test::BeamScene s = wallScene();
  const std::vector<test::BeamHit> hits = test::castBeams(s);
  std::vector<uint8_t> with_rings = bandMask(s, hits), unfolded = with_rings;
  const Scan by_ring = test::scanOf(hits, true), by_order = test::scanOf(hits, false);
  clearVerticalFeet(by_ring, BeamNeighbours(by_ring), with_rings);
  clearVerticalFeet(by_order, BeamNeighbours(by_order), unfolded);
  EXPECT_EQ(differences(unfolded, with_rings), 0u);
  EXPECT_GE(differences(unfolded, bandMask(s, hits)), 20u);
}

TEST(VerticalFeet, ChangesNothingWhenTheFileOrderHoldsNoBeams) {
  const test::BeamScene s = wallScene();
  std::vector<test::BeamHit> hits = test::castBeams(s);
  std::shuffle(hits.begin(), hits.end(), std::mt19937(7));
  std::vector<uint8_t> mask = bandMask(s, hits);
  const std::vector<uint8_t> before = mask;
  const Scan shuffled = test::scanOf(hits, false);
  const BeamNeighbours beams(shuffled);
  EXPECT_FALSE(beams.valid());
  EXPECT_EQ(clearVerticalFeet(shuffled, beams, mask), 0u);
  EXPECT_EQ(growGroundAlongBeams(shuffled, beams, mask), 0u);
  EXPECT_EQ(differences(mask, before), 0u);
  const Scan empty;
  EXPECT_EQ(clearVerticalFeet(empty, BeamNeighbours(empty), mask), 0u);
}

// The growth rule over the known beams and azimuths, bottom beam first: a non-ground point whose
// beam below, at the same or a neighbouring azimuth, is ground, closer by less than a tenth of
// the range and at most tan(10 degrees) times that lower or higher, becomes ground.
std::vector<uint8_t> grownByTheBeams(const std::vector<test::BeamHit>& hits,
                                     std::vector<uint8_t> mask, int beams, int azimuths) {
  std::map<std::pair<int, int>, std::size_t> at;
  for (std::size_t i = 0; i < hits.size(); ++i) at[{hits[i].beam, hits[i].azimuth}] = i;
  const float slope = std::tan(10.f * 3.14159265f / 180.f);
  for (int beam = beams - 2; beam >= 0; --beam) {
    for (int k = 0; k < azimuths; ++k) {
      const auto here = at.find({beam, k});
      if (here == at.end() || mask[here->second]) continue;
      const LidarPoint& p = hits[here->second].point;
      for (int da = -1; da <= 1; ++da) {
        const auto below = at.find({beam + 1, (k + da + azimuths) % azimuths});
        if (below == at.end() || !mask[below->second]) continue;
        const LidarPoint& q = hits[below->second].point;
        const float gap = horizontal(p) - horizontal(q);
        if (gap > 0.f && gap < 0.1f * horizontal(p) && std::abs(p.z - q.z) <= slope * gap) {
          mask[here->second] = 1;
          break;
        }
      }
    }
  }
  return mask;
}

TEST(BeamGroundGrowth, ReachesTheTiltedGroundFromNearTheCarAndOnlyTheWallsLowestRow) {
  const test::BeamScene s = wallScene();
  const std::vector<test::BeamHit> hits = test::castBeams(s);
  // Ground known only within 8 m of the car, as if the band had stopped there.
  std::vector<uint8_t> mask(hits.size(), 0);
  for (std::size_t i = 0; i < hits.size(); ++i) {
    mask[i] = hits[i].box < 0 && horizontal(hits[i].point) < 8.f;
  }
  const std::vector<uint8_t> start = mask;
  const Scan scan = test::scanOf(hits, true);
  const BeamNeighbours beams(scan);
  const std::size_t grown = growGroundAlongBeams(scan, beams, mask);
  EXPECT_EQ(differences(mask, grownByTheBeams(hits, start, s.beams, s.azimuths)), 0u);
  EXPECT_EQ(grown, differences(mask, start));
  std::size_t road = 0, road_reached = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const LidarPoint& p = hits[i].point;
    // Only the wall's lowest row, a few cm over the road, is as flat as the road behind it.
    if (hits[i].box >= 0 && mask[i]) {
      EXPECT_LT(p.z - s.groundHeight(p.x, p.y), 0.06f) << "wall point grown at z " << p.z;
    }
    if (hits[i].box < 0 && p.y < s.curb_y - 0.5f && horizontal(p) < 40.f) {
      ++road;
      road_reached += mask[i];
    }
  }
  // Nearly all of the road within 40 m (the rest lies past steps the rule refuses: the wall's
  // corners, the curb's riser seen from the side).
  EXPECT_GE(road_reached, road * 97 / 100) << road_reached << " of " << road;
  // The upright step after it takes that row back (as segmentGround runs them).
  clearVerticalFeet(scan, beams, mask);
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (hits[i].box >= 0) {
      EXPECT_EQ(mask[i], 0) << "wall point kept at z " << hits[i].point.z;
    }
  }
}

}  // namespace
}  // namespace lps

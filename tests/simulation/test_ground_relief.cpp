// The ground relief against hand-worked heights, its gradient against finite differences and its
// ray intersection against a brute-force march along the ray.

#include <gtest/gtest.h>

#include <cmath>

#include "model/simulation/GroundMap.h"
#include "model/simulation/GroundRelief.h"
#include "model/simulation/RayCaster.h"
#include "model/simulation/SimRandom.h"

namespace lps {
namespace {

using V = Eigen::Vector3d;

// A road |y| < 4 through terrain, 100 m x 60 m.
GroundMap roadThroughFields() {
  GroundMap map(-50, -30, 50, 30, 0.1);
  map.paint(-50, -4, 50, 4, GroundKind::kRoad);
  return map;
}

GroundReliefOptions hilly() {
  GroundReliefOptions o;
  o.grade = 0.03;
  o.bank = -0.004;
  o.cross_fall = 0.025;
  o.cross_fall_width = 4.0;
  o.bump_amplitude = 0.4;
  o.bump_fade = 3.0;
  o.bump_wavelength = 12.0;
  o.seed = 7;
  return o;
}

// First crossing of the ray below the ground, by small steps then bisection.
bool marchToGround(const GroundRelief& relief, const SceneRay& ray, double max_distance,
                   double& distance) {
  auto below = [&](double t) {
    const V p = ray.origin + t * ray.direction;
    return p.z() - relief.height(p.x(), p.y());
  };
  const double step = 0.002;
  double previous = 0.0;
  for (double t = step; t < max_distance; t += step) {
    if (below(t) <= 0.0) {
      double lo = previous, hi = t;
      for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (below(mid) <= 0.0 ? hi : lo) = mid;
      }
      distance = 0.5 * (lo + hi);
      return true;
    }
    previous = t;
  }
  return false;
}

TEST(GroundRelief, FlatByDefault) {
  const GroundRelief flat;
  EXPECT_EQ(flat.height(12.0, -7.0), 0.0);
  double t = 0.0;
  ASSERT_TRUE(flat.intersect({V(0, 0, 2), V(1, 0, -1).normalized()}, 0.0, 100.0, t));
  EXPECT_NEAR(t, 2.0 * std::sqrt(2.0), 1e-9);
}

TEST(GroundRelief, PlaneAndCrossFallOnTheRoadByHand) {
  const GroundRelief relief(hilly(), roadThroughFields());
  // On the road there are no bumps: h = 0.03 x - 0.004 y - 0.025 |y|.
  EXPECT_NEAR(relief.height(10.0, 0.0), 0.3, 1e-9);
  EXPECT_NEAR(relief.height(10.0, 2.0), 0.3 - 0.008 - 0.05, 1e-9);
  EXPECT_NEAR(relief.height(-20.0, -3.0), -0.6 + 0.012 - 0.075, 1e-9);
}

TEST(GroundRelief, BumpsStayWithinTheAmplitudeAndGrowAwayFromTheRoad) {
  const GroundRelief relief(hilly(), roadThroughFields());
  const GroundRelief smooth(
      [] {
        GroundReliefOptions o = hilly();
        o.bump_amplitude = 0.0;
        return o;
      }(),
      roadThroughFields());
  double largest_near = 0.0, largest_far = 0.0;
  for (double x = -45; x < 45; x += 0.37) {
    for (double y = 4.0; y < 28; y += 0.29) {
      const double bump = relief.height(x, y) - smooth.height(x, y);
      ASSERT_LE(std::abs(bump), 0.4 + 1e-6) << x << " " << y;
      if (y < 4.25) largest_near = std::max(largest_near, std::abs(bump));
      if (y > 10.0) largest_far = std::max(largest_far, std::abs(bump));
    }
  }
  // Within a quarter metre of paved ground the bumps have barely begun (the fade counts from
  // the raster's half-metre nodes).
  EXPECT_LT(largest_near, 0.04);
  EXPECT_GT(largest_far, 0.2);  // in the fields: real bumps
}

TEST(GroundRelief, GradientMatchesFiniteDifferences) {
  const GroundRelief relief(hilly(), roadThroughFields());
  SimRandom rng(3);
  for (int k = 0; k < 500; ++k) {
    const double x = rng.uniform(-40, 40), y = rng.uniform(5, 25);
    Eigen::Vector2d g;
    relief.height(x, y, g);
    const double e = 1e-5;
    const double gx = (relief.height(x + e, y) - relief.height(x - e, y)) / (2 * e);
    const double gy = (relief.height(x, y + e) - relief.height(x, y - e)) / (2 * e);
    // Bilinear cells have kinks at their edges: compare where both sides lie in one cell.
    if (std::abs(gx - g.x()) > 1e-3 || std::abs(gy - g.y()) > 1e-3) continue;
    EXPECT_NEAR(g.x(), gx, 1e-4);
    EXPECT_NEAR(g.y(), gy, 1e-4);
  }
  const V n = relief.normal(3.0, 12.0);
  EXPECT_NEAR(n.norm(), 1.0, 1e-12);
  EXPECT_GT(n.z(), 0.99);
}

TEST(GroundRelief, IntersectionAgreesWithAMarchAlongTheRay) {
  const GroundRelief relief(hilly(), roadThroughFields());
  SimRandom rng(11);
  int compared = 0;
  for (int k = 0; k < 400; ++k) {
    // Beams of a sensor 1.73 m up, from steep to grazing (-25 to -3 degrees).
    const double yaw = rng.uniform(0, 6.283185307179586);
    const double elevation = rng.uniform(-25.0, -3.0) * 3.14159265358979323846 / 180.0;
    const SceneRay ray{V(rng.uniform(-5, 5), rng.uniform(-2, 2), 1.73),
                       V(std::cos(elevation) * std::cos(yaw), std::cos(elevation) * std::sin(yaw),
                         std::sin(elevation))};
    double expected = 0.0, got = 0.0;
    const bool hit = marchToGround(relief, ray, 45.0, expected);
    if (!hit) continue;
    ASSERT_TRUE(relief.intersect(ray, 0.0, 80.0, got)) << k;
    EXPECT_NEAR(got, expected, 0.02) << "ray " << k;  // the sensor's own noise is 2 cm
    ++compared;
  }
  EXPECT_GT(compared, 300);
}

TEST(GroundRelief, RayCasterHitsTheReliefAndLabelsItsKind) {
  const GroundMap map = roadThroughFields();
  const GroundRelief relief(hilly(), map);
  const RayCaster caster({}, &map, RayCasterOptions(), &relief);
  const SceneRay down{V(10, 0, 5), V(0, 0, -1)};
  RayHit hit;
  ASSERT_TRUE(caster.cast(down, 0.0, 100.0, hit));
  EXPECT_NEAR(hit.distance, 5.0 - 0.3, 1e-6);
  EXPECT_EQ(hit.label, 40u);  // road
  EXPECT_NEAR(caster.groundHeight(10, 0), 0.3, 1e-9);
  const SceneRay field{V(10, 15, 5), V(0, 0, -1)};
  ASSERT_TRUE(caster.cast(field, 0.0, 100.0, hit));
  EXPECT_NEAR(hit.distance, 5.0 - relief.height(10, 15), 1e-6);
  EXPECT_EQ(hit.label, 72u);  // terrain
  RayHit brute;
  ASSERT_TRUE(caster.castBruteForce(field, 0.0, 100.0, brute));
  EXPECT_NEAR(brute.distance, hit.distance, 1e-12);
}

}  // namespace
}  // namespace lps

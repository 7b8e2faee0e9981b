// Ray casting against hand-worked solids, and the grid traversal against testing every solid.

#include <gtest/gtest.h>

#include <cmath>

#include "model/simulation/RayCaster.h"
#include "model/simulation/SimRandom.h"

namespace lps {
namespace {

using V = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

SceneRay ray(const V& origin, const V& direction) { return {origin, direction.normalized()}; }

TEST(ScenePrimitive, BoxFaceDistanceAndNormal) {
  const auto box = ScenePrimitive::box(V(10, 0, 1), V(1, 2, 1), 0.0, 50, Material::kFacade, 0.4f);
  double t;
  V n;
  ASSERT_TRUE(box.intersect(ray(V(0, 0, 1), V(1, 0, 0)), 0.0, 100.0, t, n));
  EXPECT_NEAR(t, 9.0, 1e-9);
  EXPECT_NEAR(n.x(), -1.0, 1e-9);
  EXPECT_FALSE(box.intersect(ray(V(0, 0, 1), V(1, 0, 0)), 0.0, 8.5, t, n));    // beyond max
  EXPECT_FALSE(box.intersect(ray(V(0, 3, 1), V(1, 0, 0)), 0.0, 100.0, t, n));  // passes beside
}

TEST(ScenePrimitive, TurnedBoxIsHitAtItsCorner) {
  // A unit cube turned by 45 degrees shows its vertical edge at x = 10 - sqrt(2).
  const auto box =
      ScenePrimitive::box(V(10, 0, 0), V(1, 1, 1), kPi / 4, 50, Material::kFacade, 0.4f);
  double t;
  V n;
  ASSERT_TRUE(box.intersect(ray(V(0, 0, 0.5), V(1, 0, 0)), 0.0, 100.0, t, n));
  EXPECT_NEAR(t, 10.0 - std::sqrt(2.0), 1e-9);
  // Its footprint bounds are the turned square's: +-sqrt(2).
  EXPECT_NEAR(box.boundsMax().x(), 10.0 + std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(box.boundsMin().y(), -std::sqrt(2.0), 1e-9);
}

TEST(ScenePrimitive, CylinderSideAndCap) {
  const auto pole = ScenePrimitive::cylinder(V(5, 0, 1), 0.5, 1.0, 80, Material::kPoleMetal, 0.2f);
  double t;
  V n;
  ASSERT_TRUE(pole.intersect(ray(V(0, 0, 1), V(1, 0, 0)), 0.0, 100.0, t, n));
  EXPECT_NEAR(t, 4.5, 1e-9);
  EXPECT_NEAR(n.x(), -1.0, 1e-9);
  ASSERT_TRUE(pole.intersect(ray(V(5, 0.2, 6), V(0, 0, -1)), 0.0, 100.0, t, n));
  EXPECT_NEAR(t, 4.0, 1e-9);  // top cap at z = 2
  EXPECT_NEAR(n.z(), 1.0, 1e-9);
  EXPECT_FALSE(pole.intersect(ray(V(0, 0, 2.5), V(1, 0, 0)), 0.0, 100.0, t, n));  // above it
}

TEST(ScenePrimitive, EllipsoidAlongEachAxis) {
  const auto e =
      ScenePrimitive::ellipsoid(V(10, 0, 0), V(2, 1, 0.5), 0.0, 70, Material::kFoliage, 0.3f);
  double t;
  V n;
  ASSERT_TRUE(e.intersect(ray(V(0, 0, 0), V(1, 0, 0)), 0.0, 100.0, t, n));
  EXPECT_NEAR(t, 8.0, 1e-9);
  ASSERT_TRUE(e.intersect(ray(V(10, -5, 0), V(0, 1, 0)), 0.0, 100.0, t, n));
  EXPECT_NEAR(t, 4.0, 1e-9);
  ASSERT_TRUE(e.intersect(ray(V(10, 0, 3), V(0, 0, -1)), 0.0, 100.0, t, n));
  EXPECT_NEAR(t, 2.5, 1e-9);
  // Turned by 90 degrees about the origin: centre (0, 10), long axis along y.
  const auto turned = e.transformed(kPi / 2, V(0, 0, 0));
  ASSERT_TRUE(turned.intersect(ray(V(0, -10, 0), V(0, 1, 0)), 0.0, 100.0, t, n));
  EXPECT_NEAR(t, 18.0, 1e-9);
  ASSERT_TRUE(turned.intersect(ray(V(-5, 10, 0), V(1, 0, 0)), 0.0, 100.0, t, n));
  EXPECT_NEAR(t, 4.0, 1e-9);
}

TEST(RayCaster, GroundPlaneTakesTheRasterLabel) {
  GroundMap ground(-50, -50, 50, 50, 0.5);
  ground.paint(-50, -4, 50, 4, GroundKind::kRoad);
  ground.paint(-50, 4, 50, 7, GroundKind::kSidewalk);
  const RayCaster caster({}, &ground);
  RayHit hit;
  const double e = -10.0 * kPi / 180.0;
  ASSERT_TRUE(caster.cast(ray(V(0, 0, 1.73), V(std::cos(e), 0, std::sin(e))), 0.5, 80.0, hit));
  EXPECT_NEAR(hit.distance, 1.73 / std::sin(10.0 * kPi / 180.0), 1e-9);
  EXPECT_EQ(hit.label, 40u);
  // 1.73 / tan(20 deg) = 4.75 m to the left lands on the sidewalk.
  const double f = -20.0 * kPi / 180.0;
  ASSERT_TRUE(caster.cast(ray(V(0, 0, 1.73), V(0, std::cos(f), std::sin(f))), 0.5, 80.0, hit));
  EXPECT_EQ(hit.label, 48u);
  EXPECT_FALSE(caster.cast(ray(V(0, 0, 1.73), V(1, 0, 0.1)), 0.5, 80.0, hit));  // sky
}

TEST(RayCaster, GridAnswersLikeTestingEverySolid) {
  SimRandom rng(7);
  std::vector<ScenePrimitive> solids;
  for (uint32_t i = 0; i < 400; ++i) {
    const V c(rng.uniform(-60, 60), rng.uniform(-60, 60), rng.uniform(0, 4));
    const V h(rng.uniform(0.1, 3), rng.uniform(0.1, 3), rng.uniform(0.1, 3));
    const double yaw = rng.uniform(0, 2 * kPi);
    const int kind = static_cast<int>(i % 3);
    if (kind == 0) solids.push_back(ScenePrimitive::box(c, h, yaw, i, Material::kFacade, 0.4f));
    if (kind == 1)
      solids.push_back(ScenePrimitive::cylinder(c, h.x(), h.z(), i, Material::kBark, 0.3f));
    if (kind == 2)
      solids.push_back(ScenePrimitive::ellipsoid(c, h, yaw, i, Material::kFoliage, 0.3f));
  }
  GroundMap ground(-70, -70, 70, 70, 1.0);
  for (double cell : {1.0, 2.0, 5.0}) {
    const RayCaster caster(solids, &ground, RayCasterOptions().cellSize(cell));
    int hits = 0;
    for (int r = 0; r < 3000; ++r) {
      const V origin(rng.uniform(-80, 80), rng.uniform(-80, 80), rng.uniform(0.5, 6));
      const V dir(rng.normal(), rng.normal(), 0.3 * rng.normal());
      const SceneRay q = ray(origin, dir);
      RayHit fast, slow;
      const bool a = caster.cast(q, 0.1, 90.0, fast);
      const bool b = caster.castBruteForce(q, 0.1, 90.0, slow);
      ASSERT_EQ(a, b) << "ray " << r << " cell " << cell;
      if (!a) continue;
      ++hits;
      EXPECT_NEAR(fast.distance, slow.distance, 1e-9);
      EXPECT_EQ(fast.label, slow.label);
    }
    EXPECT_GT(hits, 1000);
  }
}

}  // namespace
}  // namespace lps

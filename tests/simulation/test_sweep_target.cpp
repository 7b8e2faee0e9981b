// Casting into a scene whose things move during the sweep, and beams passing through porous
// surfaces, against hand-worked positions and shares.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/simulation/LidarSweepSimulator.h"
#include "model/simulation/SimRandom.h"
#include "model/simulation/SweepTarget.h"

namespace lps {
namespace {

using V = Eigen::Vector3d;

// A 1 m cube standing at x = 10, driving along +y at 20 m/s, over an open road.
SimulatedScene crossingCube() {
  SimulatedScene scene;
  scene.ground = GroundMap(-50, -50, 50, 50, 0.1);
  scene.ground.paint(-50, -50, 50, 50, GroundKind::kRoad);
  SceneThing cube;
  cube.label = PanopticLabels::compose(10, 1);
  cube.parts.push_back(ScenePrimitive::box(V(0, 0, 0.5), V(0.5, 0.5, 0.5), 0.0, cube.label,
                                           Material::kCarPaint, 0.2f));
  cube.position = V(10, 0, 0);
  cube.heading = 3.14159265358979323846 / 2;
  cube.speed = 20.0;
  scene.things.push_back(cube);
  return scene;
}

TEST(MovingSceneTarget, OneSliceEqualsTheSceneFrozenAtItsTime) {
  const SimulatedScene scene = crossingCube();
  const RayCaster statics(scene.static_parts, &scene.ground);
  const MovingSceneTarget target(statics, scene, 0.3, 0.1, 1);
  const RayCaster frozen(scene.primitivesAt(0.3), &scene.ground);
  SimRandom rng(2);
  for (int k = 0; k < 300; ++k) {
    const double yaw = rng.uniform(-0.5, 0.8), pitch = rng.uniform(-0.2, 0.02);
    const SceneRay ray{V(0, 0, 1.0), V(std::cos(pitch) * std::cos(yaw),
                                       std::cos(pitch) * std::sin(yaw), std::sin(pitch))};
    RayHit a, b;
    const bool hit_a = target.cast(ray, 0.5, 80.0, rng.uniform(-0.05, 0.05), a);
    const bool hit_b = frozen.cast(ray, 0.5, 80.0, b);
    ASSERT_EQ(hit_a, hit_b) << k;
    if (hit_a) {
      EXPECT_NEAR(a.distance, b.distance, 1e-9);
      EXPECT_EQ(a.label, b.label);
    }
  }
}

TEST(MovingSceneTarget, ThingsAreWhereTheyWereWhenTheBeamFired) {
  const SimulatedScene scene = crossingCube();
  const RayCaster statics(scene.static_parts, &scene.ground);
  const MovingSceneTarget target(statics, scene, 0.0, 0.1, 8);
  // Slice 0 covers dt in [-0.05, -0.0375): its moment is dt = -0.04375, when the cube's centre
  // was at y = 20 * -0.04375 = -0.875 m. A beam there hits it; a beam at the time-stamp
  // position (y = 0) passes beside its far edge (-0.375 m) and reaches the road.
  const uint32_t cube = PanopticLabels::compose(10, 1);
  auto beamAt = [](double y) { return SceneRay{V(0, 0, 0.5), V(10, y, 0).normalized()}; };
  RayHit hit;
  ASSERT_TRUE(target.cast(beamAt(-0.875), 0.5, 80.0, -0.045, hit));
  EXPECT_EQ(hit.label, cube);
  EXPECT_NEAR(hit.distance, std::hypot(9.5, 9.5 / 10.0 * 0.875), 1e-6);
  EXPECT_FALSE(target.cast(beamAt(0.0), 0.5, 80.0, -0.045, hit) && hit.label == cube);
  // The last slice: dt = +0.04375, y = +0.875.
  ASSERT_TRUE(target.cast(beamAt(0.875), 0.5, 80.0, 0.049, hit));
  EXPECT_EQ(hit.label, cube);
}

TEST(PorousSurfaces, ShareOfBeamsThroughAHedgeIsItsPassThrough) {
  // A hedge 6 m ahead with a facade 10 m ahead behind it: returns from the facade are the beams
  // that went through the foliage, minus the facade's own dropouts.
  SimulatedScene scene;
  scene.static_parts.push_back(
      ScenePrimitive::box(V(6, 0, 0), V(0.4, 30, 8), 0.0, 70, Material::kFoliage, 0.3f));
  scene.static_parts.push_back(
      ScenePrimitive::box(V(10, 0, 0), V(0.2, 40, 12), 0.0, 50, Material::kFacade, 0.4f));
  const RayCaster caster(scene.static_parts, nullptr);
  LidarSensorModel sensor;
  sensor.dropoutProbability(0.0);
  const SimulatedScan s = simulateSweep(caster, sensor, GroundPose(), SweepOptions(), 9);
  // Only beams within +-60 degrees of straight ahead reach the hedge's face.
  std::size_t hedge = 0, facade = 0;
  for (std::size_t i = 0; i < s.scan.size(); ++i) {
    const auto& p = s.scan.points[i];
    if (std::abs(std::atan2(p.y, p.x)) > 1.0) continue;
    (s.labels.semantic(i) == 70 ? hedge : facade) +=
        s.labels.semantic(i) == 50 || s.labels.semantic(i) == 70;
  }
  const SurfaceMaterial& foliage = surfaceMaterial(Material::kFoliage);
  const SurfaceMaterial& wall = surfaceMaterial(Material::kFacade);
  // Of the beams that reach the hedge, pass_through go on to the facade; the hedge keeps the
  // rest (less its own dropouts).
  const double through = foliage.pass_through * (1.0 - wall.dropout);
  const double kept = (1.0 - foliage.pass_through) * (1.0 - foliage.dropout);
  const double expected = through / (through + kept);
  const double measured = static_cast<double>(facade) / static_cast<double>(hedge + facade);
  ASSERT_GT(hedge + facade, 20000u);
  // Binomial standard error is about 0.003 here.
  EXPECT_NEAR(measured, expected, 0.015);
}

}  // namespace
}  // namespace lps

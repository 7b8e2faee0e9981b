// One sweep through hand-built scenes: occlusion, range noise, motion correction, intensity.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "model/simulation/LidarSweepSimulator.h"
#include "model/simulation/SimulatedScene.h"
#include "model/simulation/ThingShapes.h"

namespace lps {
namespace {

using V = Eigen::Vector3d;

SimulatedScene openField() {
  SimulatedScene scene;
  scene.ground = GroundMap(-100, -100, 100, 100, 0.1);
  scene.ground.paint(-100, -5, 100, 5, GroundKind::kRoad);
  return scene;
}

void addCarAt(SimulatedScene& scene, double x, uint32_t instance) {
  SimRandom rng(11);
  SceneThing car;
  car.label = PanopticLabels::compose(10, instance);
  car.parts = carParts(CarBody::kSedan, car.label, rng);
  car.position = V(x, 0, 0);
  scene.things.push_back(car);
}

std::size_t countLabel(const SimulatedScan& s, uint32_t label) {
  return static_cast<std::size_t>(
      std::count(s.labels.values().begin(), s.labels.values().end(), label));
}

SimulatedScan sweep(const SimulatedScene& scene, const SweepOptions& options = {},
                    const GroundPose& pose = {}) {
  const RayCaster caster(scene.primitivesAt(0.0), &scene.ground);
  return simulateSweep(caster, LidarSensorModel(), pose, options, 5);
}

TEST(LidarSweep, WallInFrontOfACarHidesIt) {
  SimulatedScene scene = openField();
  addCarAt(scene, 15.0, 1);
  const uint32_t car = PanopticLabels::compose(10, 1);
  const std::size_t visible = countLabel(sweep(scene), car);
  EXPECT_GT(visible, 200u);
  // A 6 m high wall 8 m ahead covers the car (at 15 m, 1.5 m high) for every beam.
  scene.static_parts.push_back(
      ScenePrimitive::box(V(8, 0, 3), V(0.2, 10, 3), 0.0, 50, Material::kFacade, 0.4f));
  const SimulatedScan hidden = sweep(scene);
  EXPECT_EQ(countLabel(hidden, car), 0u);
  EXPECT_GT(countLabel(hidden, 50), visible);
  EXPECT_EQ(hidden.labels.size(), hidden.scan.size());
}

TEST(LidarSweep, RangeNoiseIsAboutTwoCentimetres) {
  SimulatedScene scene = openField();
  scene.static_parts.push_back(
      ScenePrimitive::box(V(10.2, 0, 3), V(0.2, 30, 3), 0.0, 50, Material::kFacade, 0.4f));
  const SimulatedScan s = sweep(scene);
  // Points on the wall face x = 10: their x is the ray's range times cos(yaw) cos(elevation),
  // so the spread of x around 10 is the range noise scaled by that factor (near 1 in front).
  std::vector<double> dx;
  for (std::size_t i = 0; i < s.scan.size(); ++i) {
    const LidarPoint& p = s.scan.points[i];
    if (s.labels.raw(i) == 50 && std::abs(p.y) < 1.0 && std::abs(p.z) < 1.0) dx.push_back(p.x - 10);
  }
  ASSERT_GT(dx.size(), 100u);
  const double mean = std::accumulate(dx.begin(), dx.end(), 0.0) / dx.size();
  double var = 0;
  for (double d : dx) var += (d - mean) * (d - mean);
  EXPECT_NEAR(mean, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(var / dx.size()), 0.02, 0.005);
}

// A wall 20 m behind: its points are fired at the very start and end of the sweep (0.1 s
// apart), when a 20 m/s ego is 2 m apart.
double wallDepthSpread(bool corrected, double& mean_x) {
  SimulatedScene scene = openField();
  scene.static_parts.push_back(
      ScenePrimitive::box(V(-20.2, 0, 3), V(0.2, 30, 3), 0.0, 50, Material::kFacade, 0.4f));
  const SimulatedScan s =
      sweep(scene, SweepOptions().setSpeed(20.0).motionCorrection(corrected), GroundPose{});
  double lo = 1e9, hi = -1e9, sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.scan.size(); ++i) {
    const LidarPoint& p = s.scan.points[i];
    if (s.labels.raw(i) != 50 || std::abs(p.y) > 3.0) continue;
    lo = std::min<double>(lo, p.x);
    hi = std::max<double>(hi, p.x);
    sum += p.x;
    ++n;
  }
  mean_x = n ? sum / n : 0;
  return hi - lo;
}

TEST(LidarSweep, MotionCorrectionPutsEveryPointInTheMidSweepFrame) {
  double corrected_mean, raw_mean;
  const double corrected = wallDepthSpread(true, corrected_mean);
  const double raw = wallDepthSpread(false, raw_mean);
  EXPECT_LT(corrected, 0.2);  // noise only
  EXPECT_NEAR(corrected_mean, -20.0, 0.02);
  EXPECT_GT(raw, 1.5);  // up to 2 m of ego travel between the first and last firing
}

TEST(LidarSweep, IntensityOrderFollowsMaterials) {
  SimulatedScene scene = openField();
  scene.ground.paint(-100, -0.1, 100, 0.1, GroundKind::kLaneMarking);
  // Facing walls of two materials, and a car whose licence plate faces the sensor.
  scene.static_parts.push_back(
      ScenePrimitive::box(V(0, 12, 3), V(30, 0.2, 3), 0.0, 50, Material::kFacade, 0.45f));
  scene.static_parts.push_back(
      ScenePrimitive::box(V(0, -12, 3), V(30, 0.2, 3), 0.0, 70, Material::kFoliage, 0.33f));
  const auto material = [](Material m) { return surfaceMaterial(m).reflectivity; };
  scene.static_parts.push_back(
      ScenePrimitive::box(V(9, 0, 0.75), V(1, 0.9, 0.45), 0.0, PanopticLabels::compose(10, 1),
                          Material::kCarPaint, material(Material::kCarPaint)));
  scene.static_parts.push_back(ScenePrimitive::box(
      V(7.99, 0, 0.6), V(0.012, 0.26, 0.06), 0.0, PanopticLabels::compose(10, 2),
      Material::kLicencePlate, material(Material::kLicencePlate)));
  const SimulatedScan s = sweep(scene);
  std::map<std::string, std::pair<double, int>> sums;
  for (std::size_t i = 0; i < s.scan.size(); ++i) {
    const LidarPoint& p = s.scan.points[i];
    EXPECT_GE(p.intensity, 0.f);
    EXPECT_LE(p.intensity, 1.f);
    std::string key;
    const uint32_t sem = s.labels.semantic(i);
    if (sem == 40)
      key = std::abs(p.y) < 0.08 && p.x > 3 ? "marking" : std::abs(p.y) > 1 ? "road" : "";
    if (sem == 50) key = "building";
    if (sem == 70) key = "vegetation";
    if (sem == 10) key = s.labels.instance(i) == 2 ? "plate" : "car";
    if (key.empty()) continue;
    sums[key].first += p.intensity;
    sums[key].second += 1;
  }
  auto mean = [&](const std::string& k) {
    return sums[k].second ? sums[k].first / sums[k].second : -1.0;
  };
  ASSERT_GT(sums["plate"].second, 5);
  ASSERT_GT(sums["marking"].second, 20);
  EXPECT_GT(mean("marking"), mean("road") + 0.2);
  EXPECT_GT(mean("plate"), mean("car") + 0.3);
  EXPECT_GT(mean("building"), mean("vegetation"));
  EXPECT_NEAR(mean("road"), 0.21, 0.06);  // real SemanticKITTI road: 0.21
}

}  // namespace
}  // namespace lps

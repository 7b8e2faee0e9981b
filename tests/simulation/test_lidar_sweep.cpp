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

// Gaps between neighbouring points of one row, in azimuth steps, counted the way the sensor
// model's half-step shares were measured on the real run: a half-step gap pair is a half step
// kept after a return, a 1.5-step gap one kept after a miss, a 2-step gap a miss without one.
struct RowGaps {
  int half = 0, full = 0, one_and_a_half = 0, two = 0;
  int backwards = 0;  // a point at a smaller yaw than the one before it
};

RowGaps rowGaps(const SimulatedScan& s, int first_beam, int last_beam, double step) {
  RowGaps g;
  for (int beam = first_beam; beam <= last_beam; ++beam) {
    double previous = -1.0;
    for (std::size_t i = 0; i < s.scan.size(); ++i) {
      if (s.beams[i] != beam) continue;
      const LidarPoint& p = s.scan.points[i];
      double yaw = std::atan2(p.y, p.x) * 180.0 / 3.14159265358979323846;
      if (yaw < 0) yaw += 360.0;
      if (previous >= 0) {
        const double gap = (yaw - previous) / step;
        if (gap <= 0.0) {
          ++g.backwards;
        } else if (gap < 0.75) {
          ++g.half;
        } else if (gap < 1.25) {
          ++g.full;
        } else if (gap < 1.75) {
          ++g.one_and_a_half;
        } else if (gap < 2.25) {
          ++g.two;
        }
      }
      previous = yaw;
    }
  }
  return g;
}

TEST(LidarSweep, KeepsHalfStepsMostlyAfterAFiringWithoutReturn) {
  // Flat ground only: the lower beams hit it at 5-15 m, a tenth of their firings lost at random.
  const SimulatedScene scene = openField();
  const RayCaster caster(scene.primitivesAt(0.0), &scene.ground);
  const LidarSensorModel sensor = LidarSensorModel().dropoutProbability(0.1);
  const SimulatedScan s = simulateSweep(caster, sensor, GroundPose(), SweepOptions(), 5);
  const RowGaps g = rowGaps(s, 40, 55, sensor.azimuth_step_degrees);
  ASSERT_GT(g.one_and_a_half + g.two, 2000);
  // A miss is followed by its half step at the after-miss share (0.63, from the real run).
  const double after_miss = static_cast<double>(g.one_and_a_half) / (g.one_and_a_half + g.two);
  EXPECT_NEAR(after_miss, sensor.kept_half_step_after_miss_share, 0.03);
  // A return by its half step at the base share (0.081): two half gaps for each one kept, less
  // the one that follows each half step kept after a miss.
  const double kept_after_return = 0.5 * (g.half - g.one_and_a_half);
  EXPECT_NEAR(kept_after_return / (g.full + kept_after_return), sensor.kept_half_step_share, 0.015);
  // Every row still runs in yaw order.
  EXPECT_EQ(g.backwards, 0);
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

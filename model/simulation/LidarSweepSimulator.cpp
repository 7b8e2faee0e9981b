#include "model/simulation/LidarSweepSimulator.h"

#include <algorithm>
#include <cmath>

#include "model/simulation/SimRandom.h"

namespace lps {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;
// Scales material reflectivity onto the KITTI remission range after the incidence and distance
// factors below (about 0.8 on average).
constexpr double kRemissionGain = 1.25;

double yawDegrees(double x, double y) {
  double yaw = std::atan2(y, x) / kDegree;
  return yaw < 0.0 ? yaw + 360.0 : yaw;
}

// The ego's path at constant speed (m/s, along the heading) and yaw rate (rad/s), with the start
// heading's cosine and sine computed once and the heading's handed out with the position, so
// that a firing of a sweep costs one sincos for its heading (none when driving straight).
class SweepMotion {
 public:
  SweepMotion(const GroundPose& start, double speed, double yaw_rate)
      : start_(start),
        speed_(speed),
        yaw_rate_(yaw_rate),
        c0_(std::cos(start.heading)),
        s0_(std::sin(start.heading)) {}

  void at(double dt, double& x, double& y, double& c, double& s) const {
    if (std::abs(yaw_rate_) < 1e-9) {
      x = start_.x + speed_ * dt * c0_;
      y = start_.y + speed_ * dt * s0_;
      c = c0_;
      s = s0_;
      return;
    }
    const double heading = start_.heading + yaw_rate_ * dt;
    c = std::cos(heading);
    s = std::sin(heading);
    x = start_.x + speed_ / yaw_rate_ * (s - s0_);
    y = start_.y + speed_ / yaw_rate_ * (c0_ - c);
  }

 private:
  GroundPose start_;
  double speed_, yaw_rate_, c0_, s0_;
};

}  // namespace

GroundPose GroundPose::advanced(double speed, double yaw_rate, double dt) const {
  GroundPose out = *this;
  double c, s;
  SweepMotion(*this, speed, yaw_rate).at(dt, out.x, out.y, c, s);
  out.heading = heading + yaw_rate * dt;
  return out;
}

SimulatedScan simulateSweep(const SweepTarget& target, const LidarSensorModel& sensor,
                            const GroundPose& pose, const SweepOptions& options, uint64_t seed) {
  SimulatedScan out;
  out.scan.sensor = SensorHint::kHdl64;
  const std::vector<double> elevations = sensor.beamElevationsDegrees();
  const int firings = sensor.firingsPerRevolution();
  const double period = 1.0 / sensor.rotation_hz;
  const double step = sensor.azimuth_step_degrees;
  const std::size_t expected = static_cast<std::size_t>(elevations.size()) * firings * 3 / 4;
  out.scan.points.reserve(expected);
  out.labels.values().reserve(expected);
  out.beams.reserve(expected);
  const SweepMotion motion(pose, options.speed, options.yaw_rate);
  SimRandom calibration(0x415A'494Dull);  // per-laser azimuth offsets, fixed like the elevations
  const double ref_c = std::cos(pose.heading), ref_s = std::sin(pose.heading);
  const Eigen::Vector3d reference(pose.x, pose.y,
                                  target.groundHeight(pose.x, pose.y) + sensor.mount_height);
  for (std::size_t beam = 0; beam < elevations.size(); ++beam) {
    SimRandom rng(combineSeeds(seed, beam));
    const double azimuth_offset = calibration.uniform() * step;
    const double e = elevations[beam] * kDegree;
    const double ce = std::cos(e), se = std::sin(e);
    // Half steps: the real files keep the firing between two kept ones now and then, and mostly
    // when the kept one gave no return.
    std::size_t points_before_full_step = out.scan.points.size();
    double last_seen_yaw = -1.0;  // of this beam's latest point
    for (int j = 0; j < 2 * firings; ++j) {
      const double yaw = azimuth_offset + 0.5 * j * step;
      if (yaw >= 360.0) break;
      const bool half_step = j % 2 == 1;
      if (half_step) {
        const bool after_miss = out.scan.points.size() == points_before_full_step;
        const double keep =
            after_miss ? sensor.kept_half_step_after_miss_share : sensor.kept_half_step_share;
        if (!(rng.uniform() < keep)) continue;
      } else {
        points_before_full_step = out.scan.points.size();
      }
      const double blocked = sensor.bodyBlockedShare(static_cast<int>(beam), elevations[beam], yaw);
      if (blocked >= 1.0) continue;
      // Firing time: the head starts facing backwards, faces forward half a period later.
      const double turned = std::fmod(yaw + 180.0, 360.0) / 360.0;
      const double dt = (turned - 0.5) * period;
      double x, y, heading_c, heading_s;
      motion.at(dt, x, y, heading_c, heading_s);
      const double yaw_c = std::cos(yaw * kDegree), yaw_s = std::sin(yaw * kDegree);
      SceneRay ray;
      ray.origin = Eigen::Vector3d(x, y, target.groundHeight(x, y) + sensor.mount_height);
      // Direction at azimuth yaw + heading, by the angle sum.
      ray.direction = Eigen::Vector3d(ce * (yaw_c * heading_c - yaw_s * heading_s),
                                      ce * (yaw_s * heading_c + yaw_c * heading_s), se);
      // All draws of a firing happen before any is used, so a dropout or a pass-through does
      // not change which numbers the following firings get.
      const double lost = rng.uniform();
      const double range_noise = rng.normal(0.0, sensor.range_noise_sigma);
      const double roughness = rng.normal(0.0, 1.0);
      const double remission_noise = rng.normal(0.0, 1.0);
      const double pass_draws[2] = {rng.uniform(), rng.uniform()};
      const double depth_draw = 1.0 - rng.uniform();  // (0, 1]
      const double body_draw = rng.uniform();
      const double zero_draw = rng.uniform();
      if (body_draw < blocked) continue;
      RayHit hit;
      if (!target.cast(ray, sensor.min_range, sensor.max_range, dt, hit)) continue;
      // Porous surfaces let part of the beam through: it goes on to the next surface behind.
      for (double pass : pass_draws) {
        const SurfaceMaterial& m = surfaceMaterial(hit.material);
        if (pass >= m.pass_through) break;
        RayHit behind;
        // Nothing behind within range: the beam meets leaves further in after all.
        if (!target.cast(ray, hit.distance + 0.02, sensor.max_range, dt, behind)) break;
        hit = behind;
      }
      const SurfaceMaterial& material = surfaceMaterial(hit.material);
      const double far = hit.distance / sensor.max_range;
      const double loss = sensor.dropout_probability + material.dropout +
                          0.3 * far * far * (1.0 - std::min(1.0, 2.0 * hit.reflectivity));
      if (lost < loss) continue;
      // Porous surfaces return from somewhere inside them (exponential penetration depth).
      double penetration = -material.penetration_depth * std::log(depth_draw);
      // ... but not through the ground under a low bush.
      if (penetration > 0.0) {
        const Eigen::Vector3d deep = ray.origin + (hit.distance + penetration) * ray.direction;
        if (deep.z() < target.groundHeight(deep.x(), deep.y())) penetration = 0.0;
      }
      const double range =
          hit.distance + range_noise + material.range_jitter * roughness + penetration;
      if (range <= sensor.min_range || range >= sensor.max_range) continue;
      const Eigen::Vector3d world = ray.origin + range * ray.direction;
      Eigen::Vector3d local;
      if (options.motion_correction) {
        const Eigen::Vector3d d = world - reference;
        local =
            Eigen::Vector3d(ref_c * d.x() + ref_s * d.y(), -ref_s * d.x() + ref_c * d.y(), d.z());
      } else {
        local = range * Eigen::Vector3d(ce * yaw_c, ce * yaw_s, se);
      }
      const double distance = local.norm();
      if (distance <= sensor.min_range || distance >= sensor.max_range) continue;
      // A corrected point that moved across the 0/360 seam would start a new row when the scan
      // is unfolded; KITTI files have none there either.
      const double seen = yawDegrees(local.x(), local.y());
      if ((yaw < 90.0 && seen > 270.0) || (yaw > 270.0 && seen < 90.0)) continue;
      // A half step that motion correction moved behind the point before it would break the
      // row's yaw order, which real files keep.
      if (half_step && seen <= last_seen_yaw) continue;
      last_seen_yaw = seen;
      const double cos_incidence = std::abs(hit.normal.dot(ray.direction));
      const double remission =
          kRemissionGain * hit.reflectivity * (0.75 + 0.25 * cos_incidence) * (1.0 - 0.15 * far) +
          material.return_noise * remission_noise;
      // Weak returns read 0: dark surfaces, and more and more of all surfaces far away.
      const double far_share =
          std::clamp((range - sensor.zero_remission_start_m) /
                         (sensor.zero_remission_full_m - sensor.zero_remission_start_m),
                     0.0, 1.0);
      const double zero = material.zero_remission + (1.0 - material.zero_remission) * far_share;
      LidarPoint p;
      p.x = static_cast<float>(local.x());
      p.y = static_cast<float>(local.y());
      p.z = static_cast<float>(local.z());
      p.intensity = zero_draw < zero ? 0.f : static_cast<float>(std::clamp(remission, 0.0, 1.0));
      out.scan.points.push_back(p);
      out.labels.values().push_back(hit.label);
      out.beams.push_back(static_cast<uint8_t>(beam));
    }
  }
  return out;
}

SimulatedScan simulateSweep(const RayCaster& caster, const LidarSensorModel& sensor,
                            const GroundPose& pose, const SweepOptions& options, uint64_t seed) {
  return simulateSweep(StaticSweepTarget(caster), sensor, pose, options, seed);
}

}  // namespace lps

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

}  // namespace

GroundPose GroundPose::advanced(double speed, double yaw_rate, double dt) const {
  GroundPose out = *this;
  out.heading = heading + yaw_rate * dt;
  if (std::abs(yaw_rate) < 1e-9) {
    out.x += speed * dt * std::cos(heading);
    out.y += speed * dt * std::sin(heading);
  } else {
    out.x += speed / yaw_rate * (std::sin(out.heading) - std::sin(heading));
    out.y += speed / yaw_rate * (std::cos(heading) - std::cos(out.heading));
  }
  return out;
}

SimulatedScan simulateSweep(const RayCaster& caster, const LidarSensorModel& sensor,
                            const GroundPose& pose, const SweepOptions& options, uint64_t seed) {
  SimulatedScan out;
  out.scan.sensor = SensorHint::kHdl64;
  const std::vector<double> elevations = sensor.beamElevationsDegrees();
  const int firings = sensor.firingsPerRevolution();
  const double period = 1.0 / sensor.rotation_hz;
  const double step = sensor.azimuth_step_degrees;
  out.scan.points.reserve(static_cast<std::size_t>(elevations.size()) * firings * 3 / 4);
  SimRandom calibration(0x415A'494Dull);  // per-laser azimuth offsets, fixed like the elevations
  const double ref_c = std::cos(pose.heading), ref_s = std::sin(pose.heading);
  for (std::size_t beam = 0; beam < elevations.size(); ++beam) {
    SimRandom rng(combineSeeds(seed, beam));
    const double azimuth_offset = calibration.uniform() * step;
    const double e = elevations[beam] * kDegree;
    const double ce = std::cos(e), se = std::sin(e);
    for (int j = 0; j < firings; ++j) {
      const double yaw = azimuth_offset + j * step;
      if (yaw >= 360.0) break;
      if (sensor.hoodBlocks(elevations[beam], yaw)) continue;
      // Firing time: the head starts facing backwards, faces forward half a period later.
      const double turned = std::fmod(yaw + 180.0, 360.0) / 360.0;
      const double dt = (turned - 0.5) * period;
      const GroundPose at = pose.advanced(options.speed, options.yaw_rate, dt);
      const double a = yaw * kDegree + at.heading;
      SceneRay ray;
      ray.origin = Eigen::Vector3d(at.x, at.y, sensor.mount_height);
      ray.direction = Eigen::Vector3d(ce * std::cos(a), ce * std::sin(a), se);
      RayHit hit;
      if (!caster.cast(ray, sensor.min_range, sensor.max_range, hit)) continue;
      const SurfaceMaterial& material = surfaceMaterial(hit.material);
      // All four draws of a return happen before any is used, so a dropout does not change
      // which numbers the following returns get.
      const double lost = rng.uniform();
      const double range_noise = rng.normal(0.0, sensor.range_noise_sigma);
      const double roughness = rng.normal(0.0, material.range_jitter);
      const double remission_noise = rng.normal(0.0, material.return_noise);
      const double far = hit.distance / sensor.max_range;
      const double loss = sensor.dropout_probability + material.dropout +
                          0.3 * far * far * (1.0 - std::min(1.0, 2.0 * hit.reflectivity));
      if (lost < loss) continue;
      const double range = hit.distance + range_noise + roughness;
      if (range <= sensor.min_range || range >= sensor.max_range) continue;
      const Eigen::Vector3d world = ray.origin + range * ray.direction;
      Eigen::Vector3d local;
      if (options.motion_correction) {
        const Eigen::Vector3d d = world - Eigen::Vector3d(pose.x, pose.y, sensor.mount_height);
        local =
            Eigen::Vector3d(ref_c * d.x() + ref_s * d.y(), -ref_s * d.x() + ref_c * d.y(), d.z());
      } else {
        local =
            range * Eigen::Vector3d(ce * std::cos(yaw * kDegree), ce * std::sin(yaw * kDegree), se);
      }
      const double distance = local.norm();
      if (distance <= sensor.min_range || distance >= sensor.max_range) continue;
      // A corrected point that moved across the 0/360 seam would start a new row when the scan
      // is unfolded; KITTI files have none there either.
      const double seen = yawDegrees(local.x(), local.y());
      if ((yaw < 90.0 && seen > 270.0) || (yaw > 270.0 && seen < 90.0)) continue;
      const double cos_incidence = std::abs(hit.normal.dot(ray.direction));
      const double remission =
          kRemissionGain * hit.reflectivity * (0.75 + 0.25 * cos_incidence) * (1.0 - 0.15 * far) +
          remission_noise;
      LidarPoint p;
      p.x = static_cast<float>(local.x());
      p.y = static_cast<float>(local.y());
      p.z = static_cast<float>(local.z());
      p.intensity = static_cast<float>(std::clamp(remission, 0.0, 1.0));
      out.scan.points.push_back(p);
      out.labels.values().push_back(hit.label);
      out.beams.push_back(static_cast<uint8_t>(beam));
    }
  }
  return out;
}

}  // namespace lps

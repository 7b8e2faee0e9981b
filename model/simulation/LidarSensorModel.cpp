#include "model/simulation/LidarSensorModel.h"

#include <algorithm>
#include <cmath>

#include "model/simulation/SimRandom.h"
#include "model/simulation/VehicleBodyMask.h"

namespace lps {

std::vector<double> LidarSensorModel::beamElevationsDegrees() const {
  std::vector<double> out(beams);
  const int upper = beams / 2;
  // Fixed per-laser offsets: the same sensor in every scan, like a real calibration file.
  SimRandom calibration(0x4844'4C36'3445ull);  // "HDL64E"
  for (int b = 0; b < beams; ++b) {
    double e = b < upper ? top_elevation_degrees - b * upper_step_degrees
                         : top_elevation_degrees - (upper - 1) * upper_step_degrees -
                               block_gap_degrees - (b - upper) * lower_step_degrees;
    e += beam_elevation_jitter_degrees * (2.0 * calibration.uniform() - 1.0);
    out[b] = e;
  }
  return out;
}

bool LidarSensorModel::hoodBlocks(double elevation_degrees, double yaw_degrees) const {
  if (elevation_degrees > hood_top_elevation_degrees) return false;
  const double half_width =
      std::min(hood_max_half_width_degrees,
               hood_base_half_width_degrees +
                   hood_widening * (hood_top_elevation_degrees - elevation_degrees));
  double yaw = std::fmod(yaw_degrees, 360.0);
  if (yaw < 0) yaw += 360.0;
  return yaw < half_width || yaw > 360.0 - half_width;
}

int LidarSensorModel::firingsPerRevolution() const {
  return std::max(1, static_cast<int>(std::floor(360.0 / azimuth_step_degrees)));
}

double LidarSensorModel::bodyBlockedShare(int beam, double elevation_degrees,
                                          double yaw_degrees) const {
  if (kitti_body_mask && beams == 64) return kittiBodyBlockedShare(beam, yaw_degrees);
  return hoodBlocks(elevation_degrees, yaw_degrees) ? 1.0 : 0.0;
}

}  // namespace lps

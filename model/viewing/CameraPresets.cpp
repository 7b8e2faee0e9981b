#include "model/viewing/CameraPresets.h"

#include <cmath>

namespace lps {

CameraPose cameraPose(CameraPreset preset, double orbit_degrees,
                      const CameraPresetOptions& options) {
  CameraPose pose;
  switch (preset) {
    case CameraPreset::kBirdsEye:
      pose.position = {0.0, 0.0, options.birds_eye_height_m};
      pose.focal_point = {0.0, 0.0, 0.0};
      pose.view_up = {1.0, 0.0, 0.0};
      break;
    case CameraPreset::kDriver:
      pose.position = {-options.driver_back_m, 0.0, options.driver_height_m};
      pose.focal_point = {options.driver_look_ahead_m, 0.0, 0.0};
      pose.view_up = {0.0, 0.0, 1.0};
      break;
    case CameraPreset::kOrbit: {
      const double a = orbit_degrees * M_PI / 180.0;
      // Azimuth 0 puts the camera behind the sensor (on -x), like the driver's view.
      pose.position = {-options.orbit_radius_m * std::cos(a), -options.orbit_radius_m * std::sin(a),
                       options.orbit_height_m};
      pose.focal_point = {0.0, 0.0, 0.0};
      pose.view_up = {0.0, 0.0, 1.0};
      break;
    }
  }
  return pose;
}

}  // namespace lps

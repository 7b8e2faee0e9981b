#pragma once
// Camera placements of the 3D view, in the sensor frame (x forward, y left, z up, metres).

#include <array>

#include "model/core/ChainedSetter.h"

namespace lps {

enum class CameraPreset {
  kBirdsEye,  // straight down, forward pointing up the screen
  kDriver,    // behind and above the sensor, looking forward
  kOrbit,     // oblique view from a point on a circle around the sensor
};

struct CameraPose {
  std::array<double, 3> position{};
  std::array<double, 3> focal_point{};
  std::array<double, 3> view_up{};
};

struct CameraPresetOptions {
  double birds_eye_height_m = 90.0;
  double driver_back_m = 8.0;    // behind the sensor
  double driver_height_m = 3.0;  // above the sensor
  double driver_look_ahead_m = 20.0;
  double orbit_radius_m = 45.0;
  double orbit_height_m = 30.0;
  LPS_SETTER(birdsEyeHeight, birds_eye_height_m)
  LPS_SETTER(orbitRadius, orbit_radius_m)
};

// `orbit_degrees` is the azimuth of the orbit camera (0 = behind the sensor, counter-clockwise).
CameraPose cameraPose(CameraPreset preset, double orbit_degrees = 0.0,
                      const CameraPresetOptions& options = CameraPresetOptions());

}  // namespace lps

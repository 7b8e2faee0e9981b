#pragma once
// One 360-degree sweep of the simulated sensor through a scene: every laser's firings cast as
// exact rays, range noise, dropouts, intensity from reflectivity, incidence and distance, and
// points written in the order of real KITTI files (beam 0 = top row first, yaw rising from
// ~0 = straight ahead counter-clockwise to 360 within each row).

#include <cstdint>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"
#include "model/simulation/LidarSensorModel.h"
#include "model/simulation/RayCaster.h"
#include "model/simulation/SweepTarget.h"

namespace lps {

// Where the vehicle is on the ground plane.
struct GroundPose {
  double x = 0.0, y = 0.0;
  double heading = 0.0;  // radians, 0 = +x

  // Pose after `dt` seconds at constant speed (m/s, along the heading) and yaw rate (rad/s).
  GroundPose advanced(double speed, double yaw_rate, double dt) const;
};

struct SweepOptions {
  double speed = 0.0;     // ego speed during the sweep, m/s
  double yaw_rate = 0.0;  // rad/s
  // Express every point in the sensor frame at the moment it faces forward; false keeps each
  // point in the frame of its own firing, which is what real KITTI files look like (see
  // SequenceSimulationOptions::motion_correction).
  bool motion_correction = true;
  LPS_SETTER(setSpeed, speed)
  LPS_SETTER(yawRate, yaw_rate)
  LPS_SETTER(motionCorrection, motion_correction)
};

struct SimulatedScan {
  Scan scan;
  PanopticLabels labels;
  std::vector<uint8_t> beams;  // laser (row) of each point; not written to KITTI files
};

// `pose` is where the sensor is when it faces forward, which is the middle of the sweep: like
// the KITTI Velodyne, the rotation starts facing backwards. The sensor rides `mount_height`
// above the ground below it. `seed` drives noise, dropouts and the beams that pass through
// porous surfaces (foliage, lattice fences) to what lies behind.
SimulatedScan simulateSweep(const SweepTarget& target, const LidarSensorModel& sensor,
                            const GroundPose& pose, const SweepOptions& options, uint64_t seed);
// A scene that stands still during the sweep.
SimulatedScan simulateSweep(const RayCaster& caster, const LidarSensorModel& sensor,
                            const GroundPose& pose, const SweepOptions& options, uint64_t seed);

}  // namespace lps

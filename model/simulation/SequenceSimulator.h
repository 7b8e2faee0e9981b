#pragma once
// A simulated drive: one procedural street scene per sequence, the ego vehicle moving through
// it at constant speed and yaw rate, one sweep per 1/10 s, written in SemanticKITTI layout
// (velodyne/*.bin, labels/*.label, poses.txt, calib.txt).

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "model/core/ChainedSetter.h"
#include "model/core/Result.h"
#include "model/simulation/LidarSensorModel.h"
#include "model/simulation/LidarSweepSimulator.h"
#include "model/simulation/SimulatedScene.h"
#include "model/simulation/StreetSceneGenerator.h"

namespace lps {

struct SequenceSimulationOptions {
  int scans = 50;
  uint64_t seed = 1;
  double ego_speed = 8.0;     // m/s (29 km/h, a typical KITTI city drive)
  double ego_yaw_rate = 0.0;  // rad/s
  // Off by default: each point stays in the frame of its own firing, as in real KITTI files.
  // Corrected points leave yaw gaps at depth edges (near points move more than far ones): rows
  // 8-23 of simulated scans at 8 m/s had 164-1,038 gaps of over 0.7 degrees from a near point to
  // a far one and 850-3,060 steps back in yaw, those of the real run (frames 30, 50, 80, about
  // 10 m/s) 1-9 and 136-220; uncorrected scans have 1-8 and 0.
  bool motion_correction = false;
  LidarSensorModel sensor;
  StreetSceneOptions scene;  // route length and ego speed are filled in from the above

  LPS_SETTER(setScans, scans)
  LPS_SETTER(setSeed, seed)
  LPS_SETTER(egoSpeed, ego_speed)
  LPS_SETTER(egoYawRate, ego_yaw_rate)
  LPS_SETTER(motionCorrection, motion_correction)
  LPS_SETTER(setSensor, sensor)
  LPS_SETTER(setScene, scene)
};

class SequenceSimulator {
 public:
  // Sequence `number` gets its own scene: the seed is combined with it.
  SequenceSimulator(const SequenceSimulationOptions& options, int number);

  int scanCount() const { return options_.scans; }
  const SimulatedScene& scene() const { return *scene_; }
  const SequenceSimulationOptions& options() const { return options_; }

  // Thread-safe; the same index always gives the same scan.
  SimulatedScan simulateScan(int index) const;
  // Sensor pose of scan `index` at the middle of its sweep, in the frame of scan 0.
  Eigen::Matrix4d lidarPose(int index) const;
  GroundPose egoPose(int index) const;

 private:
  SequenceSimulationOptions options_;
  uint64_t sequence_seed_ = 0;
  // Shared so that copies of the simulator keep the caster's pointers into the scene valid.
  std::shared_ptr<const SimulatedScene> scene_;
  std::shared_ptr<const RayCaster> static_caster_;  // static solids, ground and relief
};

// KITTI-style velodyne -> left camera transform written to calib.txt (Tr).
Eigen::Matrix4d simulatedVeloToCamera();

struct SequenceWriteStats {
  int scans = 0;
  std::size_t points = 0;
  std::map<uint32_t, std::size_t> semantic_counts;  // raw semantic id -> points
};

// Writes folder/{velodyne,labels}/NNNNNN.{bin,label}, poses.txt and calib.txt. Scans are
// simulated on `threads` threads; files do not depend on the thread count.
Result<SequenceWriteStats> writeSimulatedSequence(const SequenceSimulator& simulator,
                                                  const std::string& folder, int threads = 1);

}  // namespace lps

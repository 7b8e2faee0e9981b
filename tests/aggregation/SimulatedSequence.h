#pragma once
// A simulated sequence in SemanticKITTI layout in a temporary folder, with the simulator kept
// so that tests can compute expected positions from its poses independently of poses.txt.

#include <gtest/gtest.h>

#include <string>

#include "model/annotation/MovingClasses.h"
#include "model/io/LabelFile.h"
#include "model/io/ResourcePaths.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/schema/LabelSchema.h"
#include "model/simulation/SequenceSimulator.h"
#include "tests/support/TestData.h"

namespace lps::test {

// Half the default azimuth resolution: about 58k points per scan, enough objects, fast tests.
inline SequenceSimulationOptions simulatedSequenceOptions(int scans, uint64_t seed) {
  return SequenceSimulationOptions().setScans(scans).setSeed(seed).setSensor(
      LidarSensorModel().azimuthStepDegrees(0.36));
}

struct SimulatedSequence {
  TempDir dir;
  SequenceSimulator simulator;

  SimulatedSequence(int scans, uint64_t seed)
      : simulator(simulatedSequenceOptions(scans, seed), 0) {
    auto written = writeSimulatedSequence(simulator, folder(), 2);
    EXPECT_TRUE(written) << written.message();
  }
  std::string root() const { return dir.path(); }
  std::string folder() const { return dir.file("sequences/00"); }
  std::string labelPath(std::size_t scan) const {
    std::string frame = std::to_string(scan);
    frame = std::string(6 - frame.size(), '0') + frame;
    return folder() + "/labels/" + frame + ".label";
  }
  // Scan `s` of a window starting at `first`: its LiDAR frame -> the window frame.
  Eigen::Matrix4d scanToWindow(std::size_t first, std::size_t s) const {
    return simulator.lidarPose(static_cast<int>(first)).inverse() *
           simulator.lidarPose(static_cast<int>(first + s));
  }
};

inline LabelSchema defaultSchema() {
  auto schema = LabelSchema::load(defaultSchemaPath());
  EXPECT_TRUE(schema) << schema.message();
  return schema ? *schema : LabelSchema();
}

}  // namespace lps::test

#pragma once
// Writing hand-made scans as a SemanticKITTI-layout sequence with poses, for the dataset and CLI
// tests of the consistency checks.

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "model/io/LabelFile.h"
#include "tests/support/ScanFiles.h"
#include "tests/workflow/PlantedScans.h"

namespace lps::test {

struct SequenceFrame {
  PlantedScan scan;
  bool with_labels = true;
  double x = 0.0;        // the sensor's position along x in the sequence frame
  int extra_labels = 0;  // labels beyond the point count (a mismatching file)
};

// DATASET/sequences/<name>/{velodyne,labels,poses.txt,calib.txt}; calib's Tr is the identity,
// so the poses are LiDAR poses.
inline void writeSequence(const std::string& root, const std::string& name,
                          const std::vector<SequenceFrame>& frames, bool with_poses = true) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(root) / "sequences" / name;
  fs::create_directories(folder / "velodyne");
  fs::create_directories(folder / "labels");
  std::ofstream poses;
  if (with_poses) {
    poses.open(folder / "poses.txt");
    std::ofstream(folder / "calib.txt") << "Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n";
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const std::string digits = std::to_string(f);
    const std::string stem = std::string(6 - digits.size(), '0') + digits;
    writeKittiBin((folder / "velodyne" / (stem + ".bin")).string(), frames[f].scan.scan.points);
    if (frames[f].with_labels) {
      PanopticLabels labels = frames[f].scan.labels;
      for (int k = 0; k < frames[f].extra_labels; ++k) labels.values().push_back(0);
      const auto written = writeLabelFile((folder / "labels" / (stem + ".label")).string(), labels);
      EXPECT_TRUE(written.isOk()) << written.message();
    }
    if (with_poses) poses << "1 0 0 " << frames[f].x << " 0 1 0 0 0 0 1 0\n";
  }
}

// A wall of 0.1 m spaced points, offset so that 0.2 m voxels hold 2 x 2 x 2 of them, seen from
// a sensor at x = `sensor_x`, and car `id` of 27 points driving along 0.5 m ahead of the sensor
// (so that its world voxels differ from scan to scan).
inline PlantedScan wallAndCar(double sensor_x, uint32_t car_class, uint32_t id) {
  PlantedScan s;
  const float dx = static_cast<float>(-sensor_x);
  s.addGrid(0.05f + dx, 0.05f, 0.05f, 20, 4, 4, 0.1f, PanopticLabels::compose(kBuildingId, 0));
  s.addGrid(0.5f, 3.f, 0.f, 3, 3, 3, 0.1f, PanopticLabels::compose(car_class, id));
  return s;
}

}  // namespace lps::test

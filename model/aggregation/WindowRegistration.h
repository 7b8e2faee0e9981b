#pragma once
// Poses of a window [first, last] of a sequence's scans, each scan mapped into the LiDAR frame
// of the window's first scan. Using the window's own frame (not the sequence's) keeps float
// coordinates small however far the drive has gone.

#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "model/core/Result.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/io/SensorPoses.h"

namespace lps {

struct RegisteredWindow {
  std::string sequence;
  std::size_t first = 0;  // scan indices within the sequence, inclusive
  std::size_t last = 0;
  Poses scan_to_window;  // one per scan of the window: its LiDAR frame -> the first scan's
  Eigen::Matrix4d window_to_sequence = Eigen::Matrix4d::Identity();  // first scan's LiDAR pose

  std::size_t scanCount() const { return last - first + 1; }
};

// `lidar_poses` are LiDAR poses of the whole sequence (SemanticKittiDataset::lidarPoses). Fails
// when the window is empty or out of range, or a pose is not a finite rigid transform.
Result<RegisteredWindow> registerWindow(const Poses& lidar_poses, std::size_t first,
                                        std::size_t last, std::string sequence = "");

// Reads poses.txt and calib.txt of the sequence. A sequence without poses.txt cannot be
// aggregated (its scans are still labelled one by one); the error says so.
Result<RegisteredWindow> registerWindow(const SemanticKittiDataset& dataset,
                                        const std::string& sequence, std::size_t first,
                                        std::size_t last);

}  // namespace lps

#pragma once
// KITTI odometry poses.txt (camera frame, 3x4 row-major per line) and calib.txt (Tr: velo->cam).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps {

using Poses = std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>>;

Result<Poses> readPoses(const std::string& path);
// The `Tr:` entry of calib.txt (LiDAR -> camera); identity when the file has no Tr line.
Result<Eigen::Matrix4d> readVeloToCamera(const std::string& path);
// LiDAR pose in the first scan's LiDAR frame: Tr^-1 * P_cam * Tr (as semantic-kitti-api does).
Poses cameraPosesToLidar(const Poses& camera_poses, const Eigen::Matrix4d& velo_to_cam);

}  // namespace lps

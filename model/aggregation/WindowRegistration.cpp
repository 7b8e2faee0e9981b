#include "model/aggregation/WindowRegistration.h"

#include <Eigen/LU>

namespace lps {
namespace {

// A pose file with a typo can still parse as numbers; a non-rigid matrix would silently smear
// the aggregate, so it is rejected here.
bool isRigid(const Eigen::Matrix4d& m) {
  if (!m.allFinite()) return false;
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double orthogonality =
      (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return orthogonality < 1e-3 && r.determinant() > 0.0 &&
         m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1));
}

}  // namespace

Result<RegisteredWindow> registerWindow(const Poses& lidar_poses, std::size_t first,
                                        std::size_t last, std::string sequence) {
  if (first > last) {
    return badInput("scan window " + std::to_string(first) + ".." + std::to_string(last) +
                    " is empty: the first scan comes after the last");
  }
  if (last >= lidar_poses.size()) {
    return badInput("scan window " + std::to_string(first) + ".." + std::to_string(last) +
                    " needs " + std::to_string(last + 1) + " poses, the sequence has " +
                    std::to_string(lidar_poses.size()));
  }
  for (std::size_t i = first; i <= last; ++i) {
    if (!isRigid(lidar_poses[i])) {
      return badInput("pose of scan " + std::to_string(i) +
                      " is not a rigid transform (rotation must be orthonormal, values finite)");
    }
  }
  RegisteredWindow window;
  window.sequence = std::move(sequence);
  window.first = first;
  window.last = last;
  window.window_to_sequence = lidar_poses[first];
  const Eigen::Matrix4d sequence_to_window = lidar_poses[first].inverse();
  window.scan_to_window.reserve(last - first + 1);
  for (std::size_t i = first; i <= last; ++i) {
    window.scan_to_window.push_back(sequence_to_window * lidar_poses[i]);
  }
  return window;
}

Result<RegisteredWindow> registerWindow(const SemanticKittiDataset& dataset,
                                        const std::string& sequence, std::size_t first,
                                        std::size_t last) {
  const SequenceInfo* info = dataset.sequence(sequence);
  if (!info) return badInput("sequence " + sequence + " is not in dataset " + dataset.root());
  if (info->poses_path.empty()) {
    return badInput(info->folder +
                    " has no poses.txt: its scans cannot be aggregated, label them one by one");
  }
  if (last >= info->scans.size()) {
    return badInput(info->folder + ": scan window ends at scan " + std::to_string(last) +
                    ", the sequence has " + std::to_string(info->scans.size()) + " scans");
  }
  auto poses = dataset.lidarPoses(sequence);
  if (!poses) return poses.error();
  auto window = registerWindow(*poses, first, last, sequence);
  if (!window) return badInput(info->poses_path + ": " + window.message());
  return window;
}

}  // namespace lps

#pragma once
// What the 3D view draws of an aggregate: one point per occupied voxel. It is for display only.
// A selection made on display points expands to every original point of the selected voxels
// (expand()), and edits apply to those original points, so no point is left out of an edit
// because it was not drawn.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "model/core/ChainedSetter.h"

namespace lps {

struct VoxelDisplayOptions {
  // 0.15 m draws about 320k of the 5.8M points of a simulated 50-scan window (README) and still
  // shows poles and sign posts as separate objects.
  float voxel_size = 0.15f;

  LPS_SETTER(voxelSize, voxel_size)
};

class VoxelDisplaySubset {
 public:
  // Points with a non-finite coordinate are in no voxel and never drawn.
  static VoxelDisplaySubset build(const std::vector<Eigen::Vector3f>& positions,
                                  const VoxelDisplayOptions& options = {});

  float voxelSize() const { return voxel_size_; }
  std::size_t voxelCount() const { return representatives_.size(); }
  // The drawn points: per voxel, its lowest original index. Ascending.
  const std::vector<uint32_t>& displayPoints() const { return representatives_; }
  // Original indices of the points in voxel v (display point v's voxel), ascending.
  std::vector<uint32_t> voxelMembers(std::size_t v) const;
  // Every original point in the voxels of the given display points (indices into
  // displayPoints()), ascending; out-of-range indices are skipped.
  std::vector<uint32_t> expand(const std::vector<uint32_t>& display_indices) const;

  std::size_t memoryBytes() const;

 private:
  float voxel_size_ = 0.f;
  std::vector<uint32_t> representatives_;
  std::vector<uint32_t> member_start_;  // voxelCount() + 1 entries into members_
  std::vector<uint32_t> members_;       // original indices grouped by voxel
};

}  // namespace lps

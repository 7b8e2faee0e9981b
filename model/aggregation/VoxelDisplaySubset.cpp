#include "model/aggregation/VoxelDisplaySubset.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <utility>

namespace lps {
namespace {

struct KeyedPoint {
  uint64_t key = 0;  // voxel cell, packed
  uint32_t index = 0;
};

int bitsFor(int64_t range) {
  int bits = 0;
  while (bits < 63 && (int64_t{1} << bits) <= range) ++bits;
  return bits;
}

// Least-significant-digit radix sort, 11 bits per pass (the buckets' write heads stay in cache):
// stable, so points of one voxel stay in index order. A few passes over the points beat a
// comparison sort of millions of them.
void sortByKey(std::vector<KeyedPoint>& points, int key_bits) {
  std::vector<KeyedPoint> buffer(points.size());
  constexpr int kDigitBits = 11;
  constexpr uint64_t kDigitMask = (uint64_t{1} << kDigitBits) - 1;
  std::vector<std::size_t> start(kDigitMask + 2);
  for (int shift = 0; shift < key_bits; shift += kDigitBits) {
    std::fill(start.begin(), start.end(), 0);
    for (const KeyedPoint& p : points) ++start[((p.key >> shift) & kDigitMask) + 1];
    for (std::size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
    for (const KeyedPoint& p : points) buffer[start[(p.key >> shift) & kDigitMask]++] = p;
    points.swap(buffer);
  }
}

}  // namespace

VoxelDisplaySubset VoxelDisplaySubset::build(const std::vector<Eigen::Vector3f>& positions,
                                             const VoxelDisplayOptions& options) {
  VoxelDisplaySubset subset;
  subset.voxel_size_ = options.voxel_size > 0.f ? options.voxel_size : 0.15f;
  const float inverse_size = 1.f / subset.voxel_size_;
  // Cells relative to the occupied range, packed with just the bits each axis needs.
  auto cell = [inverse_size](float v) {
    return static_cast<int64_t>(std::floor(static_cast<double>(v) * inverse_size));
  };
  int64_t lo[3] = {INT64_MAX, INT64_MAX, INT64_MAX}, hi[3] = {INT64_MIN, INT64_MIN, INT64_MIN};
  std::size_t finite = 0;
  for (const Eigen::Vector3f& p : positions) {
    if (!p.allFinite()) continue;
    ++finite;
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = std::min(lo[axis], cell(p[axis]));
      hi[axis] = std::max(hi[axis], cell(p[axis]));
    }
  }
  int bits[3] = {0, 0, 0};
  if (finite > 0) {
    for (int axis = 0; axis < 3; ++axis) bits[axis] = bitsFor(hi[axis] - lo[axis]);
  }
  // A cloud more than 2^21 voxels across on an axis (300 km at 0.15 m) is clamped there.
  for (int& b : bits) b = std::min(b, 21);
  std::vector<KeyedPoint> keyed;
  keyed.reserve(finite);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Eigen::Vector3f& p = positions[i];
    if (!p.allFinite()) continue;
    uint64_t key = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const int64_t c = std::min(cell(p[axis]) - lo[axis], (int64_t{1} << bits[axis]) - 1);
      key = (key << bits[axis]) | static_cast<uint64_t>(c);
    }
    keyed.push_back({key, static_cast<uint32_t>(i)});
  }
  // Groups each voxel's points, the lowest index first.
  sortByKey(keyed, bits[0] + bits[1] + bits[2]);
  subset.members_.reserve(keyed.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    if (k == 0 || keyed[k].key != keyed[k - 1].key) {
      subset.member_start_.push_back(static_cast<uint32_t>(k));
    }
    subset.members_.push_back(keyed[k].index);
  }
  subset.member_start_.push_back(static_cast<uint32_t>(keyed.size()));
  keyed.clear();
  keyed.shrink_to_fit();

  // Voxels ordered by their representative, so that displayPoints() is ascending.
  const std::size_t voxels = subset.member_start_.size() - 1;
  std::vector<uint32_t> order(voxels);
  for (std::size_t v = 0; v < voxels; ++v) order[v] = static_cast<uint32_t>(v);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return subset.members_[subset.member_start_[a]] < subset.members_[subset.member_start_[b]];
  });
  std::vector<uint32_t> start(voxels + 1), members;
  members.reserve(subset.members_.size());
  subset.representatives_.reserve(voxels);
  for (std::size_t v = 0; v < voxels; ++v) {
    start[v] = static_cast<uint32_t>(members.size());
    const uint32_t old = order[v];
    members.insert(members.end(), subset.members_.begin() + subset.member_start_[old],
                   subset.members_.begin() + subset.member_start_[old + 1]);
    subset.representatives_.push_back(subset.members_[subset.member_start_[old]]);
  }
  start[voxels] = static_cast<uint32_t>(members.size());
  subset.member_start_ = std::move(start);
  subset.members_ = std::move(members);
  return subset;
}

std::vector<uint32_t> VoxelDisplaySubset::voxelMembers(std::size_t v) const {
  if (v >= voxelCount()) return {};
  return std::vector<uint32_t>(members_.begin() + member_start_[v],
                               members_.begin() + member_start_[v + 1]);
}

std::vector<uint32_t> VoxelDisplaySubset::expand(
    const std::vector<uint32_t>& display_indices) const {
  std::vector<uint32_t> voxels;
  voxels.reserve(display_indices.size());
  for (uint32_t v : display_indices) {
    if (v < voxelCount()) voxels.push_back(v);
  }
  std::sort(voxels.begin(), voxels.end());
  voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
  std::vector<uint32_t> points;
  for (uint32_t v : voxels) {
    points.insert(points.end(), members_.begin() + member_start_[v],
                  members_.begin() + member_start_[v + 1]);
  }
  std::sort(points.begin(), points.end());
  return points;
}

std::size_t VoxelDisplaySubset::memoryBytes() const {
  return (representatives_.capacity() + member_start_.capacity() + members_.capacity()) *
         sizeof(uint32_t);
}

}  // namespace lps

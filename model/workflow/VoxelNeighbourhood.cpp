#include "model/workflow/VoxelNeighbourhood.h"

#include <algorithm>
#include <cmath>

namespace lps {

VoxelNeighbourhood::VoxelNeighbourhood(const std::vector<LidarPoint>& points, float radius)
    : points_(points), radius_(radius), cell_(radius > 0.f ? radius : 1e-6f) {
  grid_.reserve(points.size() / 4 + 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const LidarPoint& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const Cell c = cellOf(p);
    grid_[key(c.x, c.y, c.z)].push_back(static_cast<uint32_t>(i));
  }
}

VoxelNeighbourhood::Cell VoxelNeighbourhood::cellOf(const LidarPoint& p) const {
  return {static_cast<int64_t>(std::floor(p.x / cell_)),
          static_cast<int64_t>(std::floor(p.y / cell_)),
          static_cast<int64_t>(std::floor(p.z / cell_))};
}

// 21 bits per axis: even 1 cm cells cover +-10 km, beyond any LiDAR's range.
uint64_t VoxelNeighbourhood::key(int64_t x, int64_t y, int64_t z) {
  constexpr int64_t kBias = 1 << 20;
  constexpr uint64_t kMask = (1u << 21) - 1;
  return (static_cast<uint64_t>(x + kBias) & kMask) |
         ((static_cast<uint64_t>(y + kBias) & kMask) << 21) |
         ((static_cast<uint64_t>(z + kBias) & kMask) << 42);
}

const std::vector<uint32_t>* VoxelNeighbourhood::bucket(int64_t x, int64_t y, int64_t z) const {
  const auto it = grid_.find(key(x, y, z));
  return it == grid_.end() ? nullptr : &it->second;
}

std::vector<uint32_t> VoxelNeighbourhood::neighbours(uint32_t i) const {
  std::vector<uint32_t> out;
  forEachNeighbour(i, [&](uint32_t j) {
    out.push_back(j);
    return true;
  });
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace lps

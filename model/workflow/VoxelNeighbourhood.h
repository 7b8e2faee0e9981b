#pragma once
// Radius neighbours of points through a voxel hash whose cells are as large as the radius, so a
// query visits the 27 cells around a point instead of every point (near linear on a 124k-point
// scan, where brute force would be O(n^2)).

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "model/core/Scan.h"

namespace lps {

class VoxelNeighbourhood {
 public:
  // Non-finite points are left out of the hash and have no neighbours.
  VoxelNeighbourhood(const std::vector<LidarPoint>& points, float radius);

  float radius() const { return radius_; }
  // Calls visit(j) for every other point j within the radius of point i (distance <= radius);
  // stops early when visit returns false.
  template <class Visit>
  void forEachNeighbour(uint32_t i, Visit visit) const;
  // The neighbours of point i, ascending (for tests and small queries).
  std::vector<uint32_t> neighbours(uint32_t i) const;

 private:
  struct Cell {
    int64_t x, y, z;
  };
  Cell cellOf(const LidarPoint& p) const;
  static uint64_t key(int64_t x, int64_t y, int64_t z);
  const std::vector<uint32_t>* bucket(int64_t x, int64_t y, int64_t z) const;

  const std::vector<LidarPoint>& points_;
  float radius_;
  float cell_;
  std::unordered_map<uint64_t, std::vector<uint32_t>> grid_;
};

template <class Visit>
void VoxelNeighbourhood::forEachNeighbour(uint32_t i, Visit visit) const {
  const LidarPoint& p = points_[i];
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
  const Cell c = cellOf(p);
  const float r2 = radius_ * radius_;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        const std::vector<uint32_t>* b = bucket(c.x + dx, c.y + dy, c.z + dz);
        if (!b) continue;
        for (uint32_t j : *b) {
          if (j == i) continue;
          const LidarPoint& q = points_[j];
          const float ex = p.x - q.x, ey = p.y - q.y, ez = p.z - q.z;
          if (ex * ex + ey * ey + ez * ez <= r2 && !visit(j)) return;
        }
      }
    }
  }
}

}  // namespace lps

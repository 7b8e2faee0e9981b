#include "model/annotation/PointComponents.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace lps {
namespace {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  uint32_t find(uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];  // path halving
      x = parent_[x];
    }
    return x;
  }
  void unite(uint32_t a, uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<uint32_t> parent_;
};

// 21 bits per axis: cells of 0.1 m cover +-100 km, far beyond any LiDAR range.
uint64_t cellKey(int64_t cx, int64_t cy, int64_t cz) {
  constexpr int64_t kBias = 1 << 20;
  constexpr uint64_t kMask = (1u << 21) - 1;
  return (static_cast<uint64_t>(cx + kBias) & kMask) |
         ((static_cast<uint64_t>(cy + kBias) & kMask) << 21) |
         ((static_cast<uint64_t>(cz + kBias) & kMask) << 42);
}

}  // namespace

PointComponents connectedComponents(const std::vector<LidarPoint>& points,
                                    const std::vector<uint32_t>& subset, float distance) {
  const std::size_t n = subset.size();
  DisjointSets sets(n);
  const float cell = distance > 0.f ? distance : 1e-6f;
  const float d2 = distance * distance;

  std::vector<int64_t> cx(n), cy(n), cz(n);
  std::unordered_map<uint64_t, std::vector<uint32_t>> grid;
  grid.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const LidarPoint& p = points[subset[k]];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    cx[k] = static_cast<int64_t>(std::floor(p.x / cell));
    cy[k] = static_cast<int64_t>(std::floor(p.y / cell));
    cz[k] = static_cast<int64_t>(std::floor(p.z / cell));
    grid[cellKey(cx[k], cy[k], cz[k])].push_back(static_cast<uint32_t>(k));
  }
  for (std::size_t k = 0; k < n; ++k) {
    const LidarPoint& p = points[subset[k]];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(cellKey(cx[k] + dx, cy[k] + dy, cz[k] + dz));
          if (it == grid.end()) continue;
          for (uint32_t j : it->second) {
            if (j <= k) continue;  // each pair once
            const LidarPoint& q = points[subset[j]];
            const float ex = p.x - q.x, ey = p.y - q.y, ez = p.z - q.z;
            if (ex * ex + ey * ey + ez * ez <= d2) sets.unite(static_cast<uint32_t>(k), j);
          }
        }
      }
    }
  }

  // Roots -> provisional ids in order of first appearance, then renumber by size.
  std::vector<uint32_t> root_id(n, UINT32_MAX);
  std::vector<uint32_t> provisional(n);
  std::vector<uint32_t> sizes;
  std::vector<uint32_t> first_point;
  for (std::size_t k = 0; k < n; ++k) {
    const uint32_t r = sets.find(static_cast<uint32_t>(k));
    if (root_id[r] == UINT32_MAX) {
      root_id[r] = static_cast<uint32_t>(sizes.size());
      sizes.push_back(0);
      first_point.push_back(subset[k]);
    }
    provisional[k] = root_id[r];
    ++sizes[root_id[r]];
    first_point[root_id[r]] = std::min(first_point[root_id[r]], subset[k]);
  }
  std::vector<uint32_t> order(sizes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return sizes[a] != sizes[b] ? sizes[a] > sizes[b] : first_point[a] < first_point[b];
  });
  std::vector<uint32_t> rank(order.size());
  for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = static_cast<uint32_t>(r);

  PointComponents out;
  out.count = static_cast<uint32_t>(sizes.size());
  out.component_of.resize(n);
  for (std::size_t k = 0; k < n; ++k) out.component_of[k] = rank[provisional[k]];
  out.sizes.resize(sizes.size());
  for (std::size_t c = 0; c < sizes.size(); ++c) out.sizes[rank[c]] = sizes[c];
  return out;
}

}  // namespace lps

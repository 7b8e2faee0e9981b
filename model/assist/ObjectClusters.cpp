#include "model/assist/ObjectClusters.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace lps {
namespace {

// 21 bits per axis: +-1048576 voxels, 200 km at 0.2 m.
constexpr int64_t kAxisBias = 1 << 20;
uint64_t voxelKey(int64_t x, int64_t y, int64_t z) {
  return (static_cast<uint64_t>(x + kAxisBias) << 42) |
         (static_cast<uint64_t>(y + kAxisBias) << 21) | static_cast<uint64_t>(z + kAxisBias);
}

struct DisjointSets {
  std::vector<uint32_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(uint32_t a, uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

struct Voxel {
  int64_t x, y, z;
  bool wide;
};

}  // namespace

ObjectClusters clusterObjects(const Scan& scan, const std::vector<uint8_t>& is_ground,
                              const ObjectClusterOptions& o) {
  const std::vector<LidarPoint>& pts = scan.points;
  ObjectClusters out;
  out.cluster_of_point.assign(pts.size(), 0);
  const bool have_ground = is_ground.size() == pts.size();
  const float inv = 1.f / o.voxel_size;
  const float wide2 = o.wide_from_range * o.wide_from_range;

  std::unordered_map<uint64_t, uint32_t> voxel_index;
  voxel_index.reserve(pts.size() / 2 + 16);
  std::vector<Voxel> voxels;
  std::vector<uint32_t> voxel_of_point(pts.size(), UINT32_MAX);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const LidarPoint& p = pts[i];
    if (!p.isFinite() || (have_ground && is_ground[i])) continue;
    const int64_t x = static_cast<int64_t>(std::floor(p.x * inv));
    const int64_t y = static_cast<int64_t>(std::floor(p.y * inv));
    const int64_t z = static_cast<int64_t>(std::floor(p.z * inv));
    const auto [it, added] = voxel_index.emplace(voxelKey(x, y, z), voxels.size());
    if (added) voxels.push_back({x, y, z, p.x * p.x + p.y * p.y > wide2});
    voxel_of_point[i] = it->second;
  }

  // A voxel looks at the touching voxels that come after it in (x, y, z) order, so every pair is
  // seen once; a wide voxel looks at everything up to two voxels out, both ways.
  DisjointSets sets(voxels.size());
  const auto link = [&](uint32_t v, int64_t x, int64_t y, int64_t z) {
    const auto it = voxel_index.find(voxelKey(x, y, z));
    if (it != voxel_index.end()) sets.join(v, it->second);
  };
  for (uint32_t v = 0; v < voxels.size(); ++v) {
    const Voxel& c = voxels[v];
    const int reach = c.wide ? 2 : 1;
    for (int dx = c.wide ? -reach : 0; dx <= reach; ++dx) {
      for (int dy = -reach; dy <= reach; ++dy) {
        for (int dz = -reach; dz <= reach; ++dz) {
          const bool before = dx < 0 || (dx == 0 && (dy < 0 || (dy == 0 && dz <= 0)));
          if (!c.wide && before) continue;
          if (dx != 0 || dy != 0 || dz != 0) link(v, c.x + dx, c.y + dy, c.z + dz);
        }
      }
    }
  }

  std::vector<uint32_t> root_points(voxels.size(), 0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (voxel_of_point[i] != UINT32_MAX) ++root_points[sets.find(voxel_of_point[i])];
  }
  // Ids by first appearance in point order, so the same scan always gets the same ids.
  std::vector<uint32_t> id_of_root(voxels.size(), 0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (voxel_of_point[i] == UINT32_MAX) continue;
    const uint32_t root = sets.find(voxel_of_point[i]);
    if (static_cast<int>(root_points[root]) < o.min_cluster_points) continue;
    if (id_of_root[root] == 0) {
      id_of_root[root] = ++out.count;
      out.sizes.push_back(root_points[root]);
    }
    out.cluster_of_point[i] = id_of_root[root];
  }
  return out;
}

}  // namespace lps

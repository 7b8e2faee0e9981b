#include "model/assist/PointGraph.h"

#include <algorithm>
#include <cmath>

#include "model/assist/PointGrid.h"
#include "model/assist/PointNormals.h"

namespace lps {

PointGraph PointGraph::build(const std::vector<Eigen::Vector3f>& points,
                             const std::vector<uint32_t>& region, const PointGraphOptions& o,
                             const std::vector<uint8_t>& uncertain) {
  // Small cells: the k-nearest search widens only where the points are sparse.
  const PointGrid grid(points, 0.2f);
  const std::vector<Eigen::Vector3f> normals = pointNormals(grid, o.normal_radius);
  const bool regions = region.size() == points.size();

  // Directed k-nearest edges, then each edge both ways, duplicates dropped.
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  edges.reserve(points.size() * o.neighbours * 2);
  std::vector<std::pair<float, uint32_t>> near;
  for (std::size_t i = 0; i < points.size(); ++i) {
    // k + 1: the point itself comes first (duplicates of it may too: they join it).
    grid.nearestK(points[i], o.neighbours + 1, o.radius, near);
    std::size_t taken = 0;
    for (const auto& [d2, j] : near) {
      if (j == i || taken == static_cast<std::size_t>(o.neighbours)) continue;
      ++taken;
      edges.emplace_back(static_cast<uint32_t>(i), j);
      edges.emplace_back(j, static_cast<uint32_t>(i));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  PointGraph g;
  g.offsets_.assign(points.size() + 1, 0);
  for (const auto& [a, b] : edges) ++g.offsets_[a + 1];
  for (std::size_t i = 0; i < points.size(); ++i) g.offsets_[i + 1] += g.offsets_[i];
  g.targets_.reserve(edges.size());
  g.costs_.reserve(edges.size());
  g.lengths_.reserve(edges.size());
  for (const auto& [a, b] : edges) {
    const float length = (points[a] - points[b]).norm();
    const bool have_normals = !normals[a].isZero() && !normals[b].isZero();
    const float bend = have_normals ? 1.f - std::abs(normals[a].dot(normals[b])) : 0.f;
    float cost = length * (1.f + o.normal_weight * bend);
    if (regions && region[a] != region[b]) {
      const bool soft = uncertain.size() == points.size() && (uncertain[a] || uncertain[b]);
      cost += soft ? o.uncertain_penalty : o.region_penalty;
    }
    g.targets_.push_back(b);
    g.costs_.push_back(cost);
    g.lengths_.push_back(length);
  }
  return g;
}

}  // namespace lps

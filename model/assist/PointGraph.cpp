#include "model/assist/PointGraph.h"

#include <algorithm>
#include <cmath>

#include "model/assist/PointGrid.h"
#include "model/assist/PointNormals.h"

namespace lps {

PointGraph PointGraph::build(const std::vector<Eigen::Vector3f>& points,
                             const std::vector<uint32_t>& region, const PointGraphOptions& o) {
  const PointGrid grid(points, o.radius);
  const std::vector<Eigen::Vector3f> normals = pointNormals(grid, o.normal_radius);
  const bool regions = region.size() == points.size();

  // Directed k-nearest edges, then each edge both ways, duplicates dropped.
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  edges.reserve(points.size() * o.neighbours * 2);
  std::vector<uint32_t> near;
  std::vector<std::pair<float, uint32_t>> by_distance;
  for (std::size_t i = 0; i < points.size(); ++i) {
    grid.within(points[i], o.radius, near);
    by_distance.clear();
    for (uint32_t j : near) {
      if (j != i) by_distance.emplace_back((points[j] - points[i]).squaredNorm(), j);
    }
    const std::size_t k = std::min<std::size_t>(o.neighbours, by_distance.size());
    std::partial_sort(by_distance.begin(), by_distance.begin() + k, by_distance.end());
    for (std::size_t n = 0; n < k; ++n) {
      const uint32_t a = static_cast<uint32_t>(i), b = by_distance[n].second;
      edges.emplace_back(a, b);
      edges.emplace_back(b, a);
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
    if (regions && region[a] != region[b]) cost += o.region_penalty;
    g.targets_.push_back(b);
    g.costs_.push_back(cost);
    g.lengths_.push_back(length);
  }
  return g;
}

}  // namespace lps

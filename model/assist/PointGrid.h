#pragma once
// A hash grid over 3D points for radius and nearest-neighbour queries. A radius query looks at
// the 27 cells around it, so its radius is at most the cell edge; a nearest query searches
// shells of cells outwards and stops as soon as no farther shell can hold a nearer point.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace lps {

class PointGrid {
 public:
  // Non-finite points are left out. `cell` > 0, metres.
  PointGrid(const std::vector<Eigen::Vector3f>& points, float cell);

  float cell() const { return cell_; }
  const std::vector<Eigen::Vector3f>& points() const { return *points_; }

  // Index of the nearest point closer than `radius` (any radius), or -1. Ties: lower index.
  int64_t nearest(const Eigen::Vector3f& q, float radius) const;
  // The k nearest points closer than `radius` (any radius), nearest first, q itself included
  // when it is one of the points; (squared distance, index) pairs.
  void nearestK(const Eigen::Vector3f& q, std::size_t k, float radius,
                std::vector<std::pair<float, uint32_t>>& out) const;
  // Indices of the points within `radius` (<= cell) of q, in no particular order.
  void within(const Eigen::Vector3f& q, float radius, std::vector<uint32_t>& out) const;

 private:
  uint64_t keyOf(int64_t x, int64_t y, int64_t z) const;
  template <class Visit>
  void visitAround(const Eigen::Vector3f& q, Visit&& visit) const;

  const std::vector<Eigen::Vector3f>* points_;
  float cell_;
  float inverse_cell_;
  // Points sorted by cell; a cell's points are order_[first, first + count).
  std::vector<uint32_t> order_;
  std::unordered_map<uint64_t, std::pair<uint32_t, uint32_t>> cells_;
};

}  // namespace lps

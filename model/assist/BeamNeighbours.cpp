#include "model/assist/BeamNeighbours.h"

#include <algorithm>
#include <cmath>

#include "model/projection/ProjectionMethods.h"

namespace lps {

float horizontalRange(const LidarPoint& p) { return std::sqrt(p.x * p.x + p.y * p.y); }

BeamNeighbours::BeamNeighbours(const Scan& scan, const BeamNeighboursOptions& o) {
  PixelAssignment a;
  if (scan.hasRings()) {
    const int rings = 1 + *std::max_element(scan.rings.begin(), scan.rings.end());
    a = projectByRing(scan, RingProjectionOptions().setRings(rings).setWidth(o.image_width));
  } else {
    a = unfoldScan(scan,
                   ScanUnfoldingOptions().setWidth(o.image_width).expectedRows(o.expected_rows));
  }
  // Too few rows, or more than the sensor has: the file order is not one beam after the other.
  if (a.rows_found < o.min_rows || a.rows_found > a.height || a.height <= 1) return;
  const int rows = a.height;
  width_ = a.width;
  row_ = std::move(a.row);
  column_ = std::move(a.column);
  pixel_.assign(static_cast<std::size_t>(rows) * width_, -1);
  points_in_row_.assign(rows, {});
  // The slope z / range of every 8th point is enough to order the rows by elevation.
  constexpr std::size_t kSampleEvery = 8;
  std::vector<double> slope(rows, 0.0);
  std::vector<int> count(rows, 0);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (row_[i] < 0) continue;
    pixel_[static_cast<std::size_t>(row_[i]) * width_ + column_[i]] = static_cast<int32_t>(i);
    points_in_row_[row_[i]].push_back(static_cast<int32_t>(i));
    const float range = horizontalRange(scan.points[i]);
    if (i % kSampleEvery != 0 || range <= 0.f) continue;
    slope[row_[i]] += scan.points[i].z / range;
    ++count[row_[i]];
  }
  for (int r = 0; r < rows; ++r) {
    if (count[r] > 0) order_.push_back(r);
  }
  std::sort(order_.begin(), order_.end(),
            [&](int u, int v) { return slope[u] / count[u] > slope[v] / count[v]; });
  rank_of_row_.assign(rows, -1);
  for (std::size_t k = 0; k < order_.size(); ++k) rank_of_row_[order_[k]] = static_cast<int>(k);
}

int32_t BeamNeighbours::neighbour(int32_t i, int step, int column_offset) const {
  if (!valid() || row_[i] < 0) return -1;
  const int rank = rank_of_row_[row_[i]];
  if (rank < 0) return -1;
  const int target = rank + step;
  if (target < 0 || target >= static_cast<int>(order_.size())) return -1;
  const int column = ((column_[i] + column_offset) % width_ + width_) % width_;
  return pixel_[static_cast<std::size_t>(order_[target]) * width_ + column];
}

}  // namespace lps

#include "model/annotation/PointBounds.h"

#include <algorithm>

namespace lps {

void PointBounds::add(const LidarPoint& p) {
  if (!p.isFinite()) return;
  const std::array<float, 3> xyz = {p.x, p.y, p.z};
  if (points == 0) min = max = xyz;
  for (int a = 0; a < 3; ++a) {
    min[a] = std::min(min[a], xyz[a]);
    max[a] = std::max(max[a], xyz[a]);
  }
  ++points;
}

std::array<double, 3> PointBounds::centre() const {
  std::array<double, 3> c{};
  for (int a = 0; a < 3; ++a) c[a] = 0.5 * (static_cast<double>(min[a]) + max[a]);
  return c;
}

double PointBounds::largestExtent() const {
  double extent = 0.0;
  for (int a = 0; a < 3; ++a) extent = std::max(extent, static_cast<double>(max[a]) - min[a]);
  return extent;
}

PointBounds pointBounds(const Scan& scan, const std::vector<uint32_t>& points) {
  PointBounds bounds;
  for (uint32_t p : points) {
    if (p < scan.size()) bounds.add(scan.points[p]);
  }
  return bounds;
}

}  // namespace lps

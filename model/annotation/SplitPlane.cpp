#include "model/annotation/SplitPlane.h"

#include <algorithm>

namespace lps {

std::optional<SplitPlane> crossSplitPlane(const Scan& scan, const std::vector<uint32_t>& points) {
  double sum[2] = {0, 0}, lo[2] = {1e30, 1e30}, hi[2] = {-1e30, -1e30};
  std::size_t count = 0;
  for (uint32_t p : points) {
    if (p >= scan.size() || !scan.points[p].isFinite()) continue;
    const LidarPoint& q = scan.points[p];
    const double xy[2] = {q.x, q.y};
    for (int a = 0; a < 2; ++a) {
      sum[a] += xy[a];
      lo[a] = std::min(lo[a], xy[a]);
      hi[a] = std::max(hi[a], xy[a]);
    }
    ++count;
  }
  if (count == 0) return std::nullopt;
  const bool along_x = hi[0] - lo[0] >= hi[1] - lo[1];
  SplitPlane plane;
  plane.nx = along_x ? 1.f : 0.f;
  plane.ny = along_x ? 0.f : 1.f;
  plane.nz = 0.f;
  plane.offset = static_cast<float>(-(along_x ? sum[0] : sum[1]) / static_cast<double>(count));
  return plane;
}

}  // namespace lps

#include "model/viewing/RayPicking.h"

#include <cmath>

namespace lps {

int32_t pickPointAlongRay(const std::vector<LidarPoint>& points,
                          const std::vector<uint8_t>& visible, const Ray& ray,
                          double max_angle_radians) {
  const auto& d = ray.direction;
  const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(norm > 0.0)) return -1;
  const double dx = d[0] / norm, dy = d[1] / norm, dz = d[2] / norm;
  // Compare cosines instead of angles: no acos per point.
  const double min_cos = std::cos(max_angle_radians);
  double best_cos = min_cos;
  double best_depth = 0.0;
  int32_t best = -1;
  const bool use_mask = visible.size() == points.size();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (use_mask && !visible[i]) continue;
    const LidarPoint& p = points[i];
    if (!p.isFinite()) continue;
    const double vx = p.x - ray.origin[0], vy = p.y - ray.origin[1], vz = p.z - ray.origin[2];
    const double depth = vx * dx + vy * dy + vz * dz;
    if (depth <= 0.0) continue;
    const double length = std::sqrt(vx * vx + vy * vy + vz * vz);
    const double c = depth / length;
    if (c > best_cos || (c == best_cos && best >= 0 && depth < best_depth)) {
      best_cos = c;
      best_depth = depth;
      best = static_cast<int32_t>(i);
    }
  }
  return best;
}

}  // namespace lps

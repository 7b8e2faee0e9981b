#include "model/assist/BeamGroundGrowth.h"

#include <cmath>

namespace lps {

std::size_t growGroundAlongBeams(const Scan& scan, const BeamNeighbours& beams,
                                 std::vector<uint8_t>& is_ground,
                                 const BeamGroundGrowthOptions& o) {
  const float slope = std::tan(o.max_slope_degrees * 3.14159265f / 180.f);
  const std::vector<int>& rows = beams.rowsTopDown();
  std::size_t grown = 0;
  for (auto row = rows.rbegin(); row != rows.rend(); ++row) {
    for (int32_t i : beams.pointsInRow(*row)) {
      if (is_ground[i]) continue;
      const LidarPoint& p = scan.points[i];
      const float range = horizontalRange(p);
      if (!(range >= o.min_range && range < o.max_range)) continue;
      for (int dc = -1; dc <= 1; ++dc) {
        const int32_t j = beams.neighbour(i, +1, dc);
        if (j < 0 || !is_ground[j]) continue;
        const float gap = range - horizontalRange(scan.points[j]);
        if (gap > 0.f && gap < o.max_gap * range &&
            std::abs(p.z - scan.points[j].z) <= slope * gap) {
          is_ground[i] = 1;
          ++grown;
          break;
        }
      }
    }
  }
  return grown;
}

}  // namespace lps

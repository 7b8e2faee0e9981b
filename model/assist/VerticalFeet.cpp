#include "model/assist/VerticalFeet.h"

#include <cmath>

namespace lps {

std::size_t clearVerticalFeet(const Scan& scan, const BeamNeighbours& beams,
                              std::vector<uint8_t>& is_ground, const VerticalFeetOptions& o) {
  const float lean = std::tan(o.max_lean_degrees * 3.14159265f / 180.f);
  // The point of the next beam up, at the same or a neighbouring azimuth, that stands straight
  // above point i (and is not ground, where `off_ground`); -1 when there is none.
  const auto uprightAbove = [&](int32_t i, bool off_ground) {
    const LidarPoint& p = scan.points[i];
    const float range = horizontalRange(p);
    for (int dc = -1; dc <= 1; ++dc) {
      const int32_t j = beams.neighbour(i, -1, dc);
      if (j < 0 || (off_ground && is_ground[j])) continue;
      const float rise = scan.points[j].z - p.z;
      if (rise >= o.min_rise && std::abs(horizontalRange(scan.points[j]) - range) <= lean * rise) {
        return j;
      }
    }
    return -1;
  };
  const auto groundAbove = [&](int32_t i) {
    for (int dc = -1; dc <= 1; ++dc) {
      const int32_t j = beams.neighbour(i, -1, dc);
      if (j >= 0 && is_ground[j]) return true;
    }
    return false;
  };
  std::size_t cleared = 0;
  // Top beam first, so that a wall's foot is cleared row by row down to the ground.
  for (int row : beams.rowsTopDown()) {
    for (int32_t i : beams.pointsInRow(row)) {
      if (!is_ground[i]) continue;
      // Climb the upright surface: where it ends below `min_height` above the point with ground
      // next (on top of it or in the beam above its end), it was a curb's riser, the edge of the
      // sidewalk; a wall or a car's side stands higher or ends in something that is not ground.
      int32_t j = uprightAbove(i, true);
      for (int32_t top = j; j >= 0 && scan.points[top].z - scan.points[i].z < o.min_height;) {
        const int32_t next = uprightAbove(top, false);
        if (next < 0 ? groundAbove(top) : is_ground[next] != 0) j = -1;
        top = next;
        if (top < 0) break;
      }
      if (j >= 0) {
        is_ground[i] = 0;
        ++cleared;
      }
    }
  }
  return cleared;
}

}  // namespace lps

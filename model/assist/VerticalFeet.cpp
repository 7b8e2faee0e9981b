#include "model/assist/VerticalFeet.h"

#include <algorithm>
#include <cmath>

#include "model/projection/ProjectionMethods.h"

namespace lps {
namespace {

// The beam image: rows from the laser index where the file has one, else from the KITTI file
// order (one laser's turn after the other).
PixelAssignment beamImage(const Scan& scan, const VerticalFeetOptions& o) {
  if (scan.hasRings()) {
    const int rings = 1 + *std::max_element(scan.rings.begin(), scan.rings.end());
    return projectByRing(scan, RingProjectionOptions().setRings(rings).setWidth(o.image_width));
  }
  return unfoldScan(scan,
                    ScanUnfoldingOptions().setWidth(o.image_width).expectedRows(o.expected_rows));
}

float horizontalRange(const LidarPoint& p) { return std::sqrt(p.x * p.x + p.y * p.y); }

}  // namespace

std::size_t clearVerticalFeet(const Scan& scan, std::vector<uint8_t>& is_ground,
                              const VerticalFeetOptions& o) {
  const PixelAssignment a = beamImage(scan, o);
  // Too few rows, or more than the sensor has: the file order is not one beam after the other.
  if (a.rows_found < o.min_rows || a.rows_found > a.height || a.height <= 1) return 0;
  const int rows = a.height, width = a.width;
  // Rows by their beams' mean elevation, so that "up" does not depend on how the file or the
  // sensor numbers its lasers (the slope z / range of every 8th point is enough to order them).
  constexpr std::size_t kSampleEvery = 8;
  std::vector<double> elevation(rows, 0.0);
  std::vector<int> count(rows, 0);
  std::vector<int32_t> pixel(static_cast<std::size_t>(rows) * width, -1);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!a.hasPixel(i)) continue;
    pixel[static_cast<std::size_t>(a.row[i]) * width + a.column[i]] = static_cast<int32_t>(i);
    const float range = horizontalRange(scan.points[i]);
    if (i % kSampleEvery != 0 || range <= 0.f) continue;
    elevation[a.row[i]] += scan.points[i].z / range;
    ++count[a.row[i]];
  }
  std::vector<int> order;  // rows with points, highest beam first
  for (int r = 0; r < rows; ++r) {
    if (count[r] > 0) order.push_back(r);
  }
  std::sort(order.begin(), order.end(),
            [&](int u, int v) { return elevation[u] / count[u] > elevation[v] / count[v]; });
  // Ground points per row, so that each row is visited after the row above it has been cleared.
  std::vector<std::vector<int32_t>> ground_in_row(rows);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (is_ground[i] && a.hasPixel(i)) ground_in_row[a.row[i]].push_back(static_cast<int32_t>(i));
  }
  std::vector<int> rank_of_row(rows, -1);
  for (std::size_t k = 0; k < order.size(); ++k) rank_of_row[order[k]] = static_cast<int>(k);
  const float lean = std::tan(o.max_lean_degrees * 3.14159265f / 180.f);
  // The point of the next beam up, at the same or a neighbouring azimuth, that stands straight
  // above point i (and is not ground, where `off_ground`); -1 when there is none.
  const auto uprightAbove = [&](int32_t i, bool off_ground) {
    const int rank = rank_of_row[a.row[i]];
    if (rank <= 0) return -1;
    const int up = order[rank - 1];
    const LidarPoint& p = scan.points[i];
    const float range = horizontalRange(p);
    for (int dc = -1; dc <= 1; ++dc) {
      const int c = (a.column[i] + dc + width) % width;
      const int32_t j = pixel[static_cast<std::size_t>(up) * width + c];
      if (j < 0 || (off_ground && is_ground[j])) continue;
      const float rise = scan.points[j].z - p.z;
      if (rise >= o.min_rise && std::abs(horizontalRange(scan.points[j]) - range) <= lean * rise) {
        return j;
      }
    }
    return -1;
  };
  const auto groundAbove = [&](int32_t i) {
    const int rank = rank_of_row[a.row[i]];
    if (rank <= 0) return false;
    for (int dc = -1; dc <= 1; ++dc) {
      const int32_t j = pixel[static_cast<std::size_t>(order[rank - 1]) * width +
                              (a.column[i] + dc + width) % width];
      if (j >= 0 && is_ground[j]) return true;
    }
    return false;
  };
  std::size_t cleared = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    for (int32_t i : ground_in_row[order[k]]) {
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

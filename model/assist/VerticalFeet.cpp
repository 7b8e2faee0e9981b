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
  if (a.rows_found < o.min_rows || a.height <= 1) return 0;
  const int rows = a.height, width = a.width;
  // Rows by their beams' mean elevation angle, so that "up" does not depend on how the file or
  // the sensor numbers its lasers.
  // (the slope z / range of a few of each row's points is enough to order them).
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
  std::sort(order.begin(), order.end(), [&](int u, int v) {
    return elevation[u] / count[u] > elevation[v] / count[v];
  });
  // Ground points per row, so that each row is visited after the row above it has been cleared.
  std::vector<std::vector<int32_t>> ground_in_row(rows);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (is_ground[i] && a.hasPixel(i)) ground_in_row[a.row[i]].push_back(static_cast<int32_t>(i));
  }
  const float lean = std::tan(o.max_lean_degrees * 3.14159265f / 180.f);
  std::size_t cleared = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const int up = order[k - 1];
    for (int32_t i : ground_in_row[order[k]]) {
      const LidarPoint& p = scan.points[i];
      const float range = horizontalRange(p);
      bool upright = false;
      for (int dc = -1; dc <= 1 && !upright; ++dc) {
        const int c = (a.column[i] + dc + width) % width;
        const int32_t j = pixel[static_cast<std::size_t>(up) * width + c];
        if (j < 0 || is_ground[j]) continue;
        const float rise = scan.points[j].z - p.z;
        upright = rise >= o.min_rise && std::abs(horizontalRange(scan.points[j]) - range) <= lean * rise;
      }
      if (upright) {
        is_ground[i] = 0;
        ++cleared;
      }
    }
  }
  return cleared;
}

}  // namespace lps

#include "model/projection/ProjectionMethods.h"

#include <algorithm>
#include <cmath>

namespace lps {
namespace {

constexpr double kPi = 3.14159265358979323846;

PixelAssignment emptyAssignment(std::size_t n, int height, int width) {
  PixelAssignment a;
  a.height = height;
  a.width = width;
  a.row.assign(n, -1);
  a.column.assign(n, -1);
  return a;
}

}  // namespace

int columnOfYaw(double phi, int width) {
  const int u = static_cast<int>(std::floor(0.5 * (1.0 - phi / kPi) * width));
  return std::clamp(u, 0, width - 1);
}

PixelAssignment unfoldScan(const Scan& scan, const ScanUnfoldingOptions& options) {
  const std::size_t n = scan.size();
  PixelAssignment a = emptyAssignment(n, options.expected_rows, options.width);
  int current_row = 0;
  bool have_previous = false;
  double previous_yaw = 0.0;
  std::size_t outside = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = scan.points[i];
    if (!p.isFinite()) continue;
    const double phi = std::atan2(static_cast<double>(p.y), static_cast<double>(p.x));
    double yaw = phi * 180.0 / kPi;
    if (yaw < 0.0) yaw += 360.0;
    if (have_previous && previous_yaw - yaw > options.yaw_jump_degrees) ++current_row;
    previous_yaw = yaw;
    have_previous = true;
    if (current_row >= options.expected_rows) {
      ++outside;
      continue;
    }
    a.row[i] = current_row;
    a.column[i] = columnOfYaw(phi, options.width);
  }
  a.rows_found = have_previous ? current_row + 1 : 0;
  if (a.rows_found != options.expected_rows) {
    a.warnings.push_back("scan unfolding found " + std::to_string(a.rows_found) +
                         " rows, the sensor has " + std::to_string(options.expected_rows) +
                         (outside ? "; " + std::to_string(outside) +
                                        " points beyond the last row have no pixel"
                                  : std::string()));
  }
  return a;
}

PixelAssignment projectSpherical(const Scan& scan, const SphericalProjectionOptions& options) {
  const std::size_t n = scan.size();
  PixelAssignment a = emptyAssignment(n, options.height, options.width);
  const double up = options.fov_up_degrees * kPi / 180.0;
  const double down = options.fov_down_degrees * kPi / 180.0;
  const double fov = std::abs(up) + std::abs(down);
  std::vector<bool> used(options.height, false);
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = scan.points[i];
    const double range = p.range();
    if (!p.isFinite() || range <= 0.0) continue;
    const double pitch = std::asin(std::clamp(p.z / range, -1.0, 1.0));
    const double v = (1.0 - (pitch + std::abs(down)) / fov) * options.height;
    const int row = std::clamp(static_cast<int>(std::floor(v)), 0, options.height - 1);
    a.row[i] = row;
    a.column[i] = columnOfYaw(std::atan2(p.y, p.x), options.width);
    used[row] = true;
  }
  a.rows_found = static_cast<int>(std::count(used.begin(), used.end(), true));
  return a;
}

PixelAssignment projectByRing(const Scan& scan, const RingProjectionOptions& options) {
  const std::size_t n = scan.size();
  PixelAssignment a = emptyAssignment(n, options.rings, options.width);
  if (!scan.hasRings()) {
    a.warnings.push_back(scan.source_path + ": the scan has no ring indices");
    return a;
  }
  std::vector<bool> used(options.rings, false);
  std::size_t bad_ring = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = scan.points[i];
    if (!p.isFinite()) continue;
    const int ring = scan.rings[i];
    if (ring >= options.rings) {
      ++bad_ring;
      continue;
    }
    const int row = options.ring_zero_at_top ? ring : options.rings - 1 - ring;
    a.row[i] = row;
    a.column[i] = columnOfYaw(std::atan2(p.y, p.x), options.width);
    used[row] = true;
  }
  a.rows_found = static_cast<int>(std::count(used.begin(), used.end(), true));
  if (bad_ring) {
    a.warnings.push_back(std::to_string(bad_ring) + " points have a ring index >= " +
                         std::to_string(options.rings) + " and no pixel");
  }
  return a;
}

}  // namespace lps

#include "model/projection/ProjectionMethods.h"

#include <algorithm>
#include <cmath>

#include "model/core/VectorClones.h"
#include "model/projection/FastAtan2.h"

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

// For a chunk of points: finiteness, yaw in [0, 360) degrees, and the column where it is at
// least `column_margin` inside a pixel (-1 elsewhere), all from fastAtan2 in float.
LPS_VECTOR_CLONES
void approximateAngles(const LidarPoint* __restrict points, std::size_t count, int width,
                       float column_margin, float* __restrict yaw_of, int32_t* __restrict column_of,
                       int32_t* __restrict finite) {
  const float w = static_cast<float>(width);
  for (std::size_t j = 0; j < count; ++j) {
    const LidarPoint& p = points[j];
    // v * 0 is 0 for finite v and NaN for inf / NaN: isFinite() without branches.
    finite[j] = (p.x * 0.f + p.y * 0.f + p.z * 0.f + p.intensity * 0.f) == 0.f;
    const float phi = fastAtan2(p.y, p.x);
    const float yaw = phi * static_cast<float>(180.0 / kPi);
    yaw_of[j] = yaw < 0.f ? yaw + 360.f : yaw;
    const float u_any = (0.5f - phi * static_cast<float>(0.5 / kPi)) * w;
    const float u = u_any > -1.f && u_any < w + 1.f ? u_any : 0.f;  // NaN for non-finite
    // u > -1, so truncating u + 1 floors it.
    const int32_t column = static_cast<int32_t>(u + 1.f) - 1;
    const float inside = u - static_cast<float>(column);
    const int32_t clamped = std::clamp(column, 0, width - 1);
    column_of[j] = inside > column_margin && inside < 1.f - column_margin ? clamped : -1;
  }
}

}  // namespace

int columnOfYaw(double phi, int width) {
  const int u = static_cast<int>(std::floor(0.5 * (1.0 - phi / kPi) * width));
  return std::clamp(u, 0, width - 1);
}

PixelAssignment unfoldScan(const Scan& scan, const ScanUnfoldingOptions& options) {
  const std::size_t n = scan.size();
  PixelAssignment a = emptyAssignment(n, options.expected_rows, options.width);
  // Yaw and column come from fastAtan2 in float, a chunk of points at a time in loops that
  // vectorise. Where the error bound of those values (fastAtan2's plus float rounding, a few
  // ulps of 360 and of W) could change a decision, std::atan2 in double decides: a row jump
  // near the threshold, a column near a pixel edge. So every point lands exactly where the
  // exact formula puts it.
  constexpr double kUlp = 1.0 / (1 << 23);
  const float jump = static_cast<float>(options.yaw_jump_degrees);
  const float yaw_margin =
      static_cast<float>(2.0 * (kFastAtan2ErrorBound * 180.0 / kPi + 4.0 * 360.0 * kUlp) +
                         2.0 * 360.0 * kUlp + std::abs(options.yaw_jump_degrees - jump));
  const float column_margin = static_cast<float>(
      kFastAtan2ErrorBound * options.width / (2.0 * kPi) + 8.0 * options.width * kUlp);
  auto exactPhi = [&](std::size_t i) {
    return std::atan2(static_cast<double>(scan.points[i].y), static_cast<double>(scan.points[i].x));
  };
  auto exactYaw = [&](std::size_t i) {
    const double yaw = exactPhi(i) * 180.0 / kPi;
    return yaw < 0.0 ? yaw + 360.0 : yaw;
  };
  int current_row = 0;
  bool have_previous = false;
  float previous_yaw = 0.f;
  std::size_t previous = 0;
  std::size_t outside = 0;
  constexpr std::size_t kChunk = 1024;  // a chunk's values stay in L1
  float yaw_of[kChunk];
  int32_t column_of[kChunk];  // -1: too close to a pixel edge, std::atan2 decides
  int32_t finite[kChunk];
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t count = std::min(kChunk, n - begin);
    const LidarPoint* points = scan.points.data() + begin;
    approximateAngles(points, count, options.width, column_margin, yaw_of, column_of, finite);
    for (std::size_t j = 0; j < count; ++j) {
      if (!finite[j]) continue;
      const std::size_t i = begin + j;
      const float yaw = yaw_of[j];
      if (have_previous) {
        const float drop = previous_yaw - yaw;
        const bool starts_row = std::abs(drop - jump) > yaw_margin
                                    ? drop > jump
                                    : exactYaw(previous) - exactYaw(i) > options.yaw_jump_degrees;
        current_row += starts_row;
      }
      previous_yaw = yaw;
      previous = i;
      have_previous = true;
      if (current_row >= options.expected_rows) {
        ++outside;
        continue;
      }
      a.row[i] = current_row;
      a.column[i] = column_of[j] >= 0 ? column_of[j] : columnOfYaw(exactPhi(i), options.width);
    }
  }
  a.rows_found = have_previous ? current_row + 1 : 0;
  if (a.rows_found != options.expected_rows) {
    a.warnings.push_back(
        "scan unfolding found " + std::to_string(a.rows_found) + " rows, the sensor has " +
        std::to_string(options.expected_rows) +
        (outside ? "; " + std::to_string(outside) + " points beyond the last row have no pixel"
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

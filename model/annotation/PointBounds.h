#pragma once
// The axis-aligned box around some points of a scan (an instance, a selection), over the finite
// points only: one NaN would make every figure of the box NaN. The 3D view's instance boxes and
// the camera framing of an instance share it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/core/Scan.h"

namespace lps {

struct PointBounds {
  std::array<float, 3> min{};
  std::array<float, 3> max{};
  std::size_t points = 0;  // finite points inside

  bool empty() const { return points == 0; }
  // Grows the box by `p`; a point that is not finite is skipped.
  void add(const LidarPoint& p);
  std::array<double, 3> centre() const;
  // The largest edge of the box, in metres.
  double largestExtent() const;
};

// The bounds of the finite `points` of `scan`; indices past the scan are skipped.
PointBounds pointBounds(const Scan& scan, const std::vector<uint32_t>& points);

}  // namespace lps

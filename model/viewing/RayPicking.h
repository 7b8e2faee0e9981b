#pragma once
// Picking a point of the cloud under the mouse, done on the CPU so that it does not depend on
// the GL driver: the point closest in angle to the viewing ray, within a tolerance.

#include <array>
#include <cstdint>
#include <vector>

#include "model/core/Scan.h"

namespace lps {

struct Ray {
  std::array<double, 3> origin{};
  std::array<double, 3> direction{};  // need not be normalised
};

// Index of the point whose direction from the ray origin makes the smallest angle with the ray,
// among points in front of the origin with `visible` set (empty = all) and an angle under
// `max_angle_radians`; ties go to the nearer point. -1 when none qualifies.
int32_t pickPointAlongRay(const std::vector<LidarPoint>& points,
                          const std::vector<uint8_t>& visible, const Ray& ray,
                          double max_angle_radians);

}  // namespace lps

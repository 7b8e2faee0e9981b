#pragma once
// Moves the 3D view's camera onto a set of points, keeping the viewing direction, so that they
// fill about a third of the view (the instance panel's Frame and the Problems dock use it).

#include <cstdint>
#include <vector>

#include "model/core/Scan.h"

namespace lps {

class PointCloudView;

// False (camera unchanged) when `points` has no finite point.
bool framePoints(PointCloudView* view, const Scan& scan, const std::vector<uint32_t>& points);

}  // namespace lps

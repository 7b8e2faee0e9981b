#pragma once
// 3D connected components of a point subset: two points are connected when they are at most
// `distance` apart, and components are the transitive closure. A voxel hash with cells of that
// size limits the search to the 27 neighbouring cells, so the cost is near linear, not O(n^2).

#include <cstdint>
#include <vector>

#include "model/core/Scan.h"

namespace lps {

struct PointComponents {
  // Component of each subset element (same order as the subset), 0..count-1, numbered so that
  // component 0 is the largest; ties go to the component holding the smaller point index.
  std::vector<uint32_t> component_of;
  uint32_t count = 0;
  std::vector<uint32_t> sizes;  // points per component
};

// Non-finite points are components of their own.
PointComponents connectedComponents(const std::vector<LidarPoint>& points,
                                    const std::vector<uint32_t>& subset, float distance);

}  // namespace lps

#pragma once
// Axis-aligned 3D boxes around the instances of thing classes, for the 3D view's box overlay.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct InstanceBox {
  uint32_t semantic = 0;  // raw id
  uint32_t instance = 0;
  std::array<float, 3> min{};
  std::array<float, 3> max{};
  std::size_t points = 0;
};

// One box per (semantic, instance > 0) whose learning class is a thing, over its finite points,
// ordered by (semantic, instance). Instances with fewer than `min_points` points are left out.
std::vector<InstanceBox> instanceBoxes(const Scan& scan, const PanopticLabels& labels,
                                       const LabelSchema& schema, std::size_t min_points = 1);

}  // namespace lps

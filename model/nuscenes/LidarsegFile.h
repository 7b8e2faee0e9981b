#pragma once
// nuScenes-lidarseg label files (`{token}_lidarseg.bin`): one uint8 per point, the index of the
// point's general class in category.json (0..31), same order as the .pcd.bin.

#include <cstddef>
#include <cstdint>
#include <string>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"

namespace lps {

// nuScenes general classes: lidarseg indices 0 (noise) .. 31 (vehicle.ego).
constexpr uint32_t kNuScenesGeneralClassCount = 32;

// Semantic = general class index, instance 0. `expected_points` = 0 skips the count check;
// an index above 31 is reported with its point.
Result<PanopticLabels> readLidarsegFile(const std::string& path, std::size_t expected_points = 0);

}  // namespace lps

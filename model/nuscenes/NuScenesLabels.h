#pragma once
// nuScenes label files picked by name, for callers that take "a label file" (lps info/project,
// the studio): `.npz` -> Panoptic nuScenes (class*1000+instance), `_lidarseg.bin` -> lidarseg.
// Either way semantic = nuScenes general class, instance as stored (0 for lidarseg).

#include <cstddef>
#include <string>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"

namespace lps {

bool isNuScenesLabelPath(const std::string& path);

// `expected_points` = 0 skips the count check; other names are refused with a message.
Result<PanopticLabels> readNuScenesLabels(const std::string& path, std::size_t expected_points = 0);

}  // namespace lps

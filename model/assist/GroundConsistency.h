#pragma once
// Labels that agree with the geometry: a ground class (GroundScore.h: road, parking, sidewalk,
// other-ground, terrain, lane-marking) only on points a ground segmentation marks as ground, any
// other class only off them. Vegetation may be either: grass and low bushes are ground to the
// segmentation now and then, as the Patchwork++ protocol allows. Used on pseudo labels, where a
// weak teacher's "road" on a wall or "car" on the street costs more than no label at all.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"

namespace lps {

// Sets every point whose label disagrees with `is_ground` (1 = ground) to 0 (unlabelled, no
// instance) and returns how many it set. Unlabelled points stay as they are.
Result<std::size_t> dropGroundInconsistentLabels(PanopticLabels& labels,
                                                 const std::vector<uint8_t>& is_ground);

}  // namespace lps

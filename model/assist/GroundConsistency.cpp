#include "model/assist/GroundConsistency.h"

#include <string>

#include "model/assist/GroundScore.h"

namespace lps {

Result<std::size_t> dropGroundInconsistentLabels(PanopticLabels& labels,
                                                 const std::vector<uint8_t>& is_ground) {
  if (is_ground.size() != labels.size()) {
    return badInput("ground mask has " + std::to_string(is_ground.size()) + " points, labels " +
                    std::to_string(labels.size()));
  }
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const uint32_t semantic = labels.semantic(i);
    // Vegetation, which the ground score leaves out, may lie on either side.
    if (semantic == 0 || isUnscoredForGround(semantic)) continue;
    if (isGroundClass(semantic) == (is_ground[i] != 0)) continue;
    labels.set(i, 0u);
    ++dropped;
  }
  return dropped;
}

}  // namespace lps

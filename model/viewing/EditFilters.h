#pragma once
// What an annotator hides while editing, besides whole classes: the ground below a height, the
// points beyond a range, or everything already labelled. Hidden points are neither drawn nor
// touched by a tool, so a brush over a car cannot paint the road under it.

#include <cstdint>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"
#include "model/viewing/ClassVisibility.h"

namespace lps {

struct EditFilters {
  bool hide_below_height = false;
  // Sensor frame; the HDL-64E of KITTI sits 1.73 m above the road.
  float ground_height_m = -1.4f;
  float max_range_m = 0.f;  // 0 = no range limit
  bool only_unlabelled = false;
  LPS_SETTER(hideBelowHeight, hide_below_height)
  LPS_SETTER(groundHeightM, ground_height_m)
  LPS_SETTER(maxRangeM, max_range_m)
  LPS_SETTER(onlyUnlabelled, only_unlabelled)
  bool hidesNothing() const { return !hide_below_height && max_range_m <= 0.f && !only_unlabelled; }
};

// One flag per point (1 = drawn and editable): the class visibility and the filters together.
std::vector<uint8_t> editablePoints(const Scan& scan, const PanopticLabels* labels,
                                    const ClassVisibility& classes, const EditFilters& filters);

// Whether one point passes; the same rule as editablePoints.
bool isEditable(const LidarPoint& point, uint32_t label, bool have_label,
                const ClassVisibility& classes, const EditFilters& filters);

}  // namespace lps

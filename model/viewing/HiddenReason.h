#pragma once
// Why a point is neither drawn nor editable: the status bar says it for the hovered point, so an
// annotator knows which switch brings it back. The same rule as isEditable (EditFilters.h).

#include <cstdint>

#include "model/core/Scan.h"
#include "model/viewing/ClassVisibility.h"
#include "model/viewing/EditFilters.h"

namespace lps {

enum class HiddenReason {
  kShown,
  kClassSwitchedOff,  // its class is unticked in the class panel
  kGroundHidden,      // it is ground and the class panel hides the ground
  kEditFilters,       // below the height, beyond the range, or labelled with "only unlabelled"
};

// `label` is the raw SemanticKITTI value; without labels only the edit filters apply.
HiddenReason hiddenReason(const LidarPoint& point, uint32_t label, bool have_label,
                          const ClassVisibility& classes, const EditFilters& filters);

}  // namespace lps

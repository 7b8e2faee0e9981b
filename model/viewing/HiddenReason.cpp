#include "model/viewing/HiddenReason.h"

namespace lps {

HiddenReason hiddenReason(const LidarPoint& point, uint32_t label, bool have_label,
                          const ClassVisibility& classes, const EditFilters& filters) {
  const uint32_t semantic = label & 0xFFFFu;
  if (have_label && !classes.isClassShown(semantic)) return HiddenReason::kClassSwitchedOff;
  if (have_label && !classes.isVisible(semantic)) return HiddenReason::kGroundHidden;
  if (!isEditable(point, label, have_label, ClassVisibility(), filters)) {
    return HiddenReason::kEditFilters;
  }
  return HiddenReason::kShown;
}

}  // namespace lps

#include "model/assist/CarryOverPlan.h"

namespace lps {

CarryOverPlan planCarryOver(const PanopticLabels& carried, const PanopticLabels& current,
                            bool replace_labelled, const std::vector<uint8_t>& editable) {
  CarryOverPlan plan;
  if (carried.size() != current.size()) return plan;
  const bool all_editable = editable.size() != current.size();
  for (std::size_t i = 0; i < carried.size(); ++i) {
    const uint32_t label = carried.raw(i);
    if (label == 0 || (!all_editable && !editable[i])) continue;
    if (current.semantic(i) != 0 && !replace_labelled) {
      if (current.raw(i) != label) ++plan.kept_labelled;
      continue;
    }
    if (current.raw(i) == label) continue;
    plan.points.push_back(static_cast<uint32_t>(i));
    plan.labels.push_back(label);
  }
  return plan;
}

}  // namespace lps

#include "model/assist/GroundLabelPlan.h"

namespace lps {

bool isSplitGroundClass(uint32_t s) { return s == 40 || s == 44 || s == 48 || s == 72; }

GroundLabelPlan planGroundLabels(const std::vector<uint8_t>& is_ground, uint32_t chosen_class,
                                 const PanopticLabels* prediction,
                                 const std::vector<uint8_t>& editable) {
  GroundLabelPlan plan;
  const bool split = prediction && prediction->size() == is_ground.size();
  const bool filtered = editable.size() == is_ground.size();
  for (std::size_t i = 0; i < is_ground.size(); ++i) {
    if (!is_ground[i] || (filtered && !editable[i])) continue;
    uint32_t semantic = chosen_class;
    if (split && isSplitGroundClass(prediction->semantic(i))) semantic = prediction->semantic(i);
    plan.points.push_back(static_cast<uint32_t>(i));
    plan.labels.push_back(PanopticLabels::compose(semantic, 0));
  }
  return plan;
}

}  // namespace lps

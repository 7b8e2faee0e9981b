#pragma once
// Which points of an open scan take the labels carried from the previous scan
// (LabelCarryOver.h) when an annotator asks for them: points something was carried to, that the
// edit filters leave editable and whose label differs; points the annotator already labelled
// only when `replace_labelled` is set. Uncarried points keep whatever they have.

#include <cstdint>
#include <vector>

#include "model/core/PanopticLabels.h"

namespace lps {

struct CarryOverPlan {
  std::vector<uint32_t> points;   // ascending
  std::vector<uint32_t> labels;   // raw label per point of `points`
  std::size_t kept_labelled = 0;  // carried points left alone because they have a class
};

// `editable` empty: every point may change.
CarryOverPlan planCarryOver(const PanopticLabels& carried, const PanopticLabels& current,
                            bool replace_labelled, const std::vector<uint8_t>& editable = {});

}  // namespace lps

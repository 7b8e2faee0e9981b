#include "inference/pseudo/ControlParameterTable.h"

#include <cmath>
#include <limits>

namespace lps::inference {

#define LPS_CONTROL_FIELD(field, is_integer, head, lo, hi)                              \
  ControlParameterField {                                                               \
#field, is_integer, head, lo, hi,                                                     \
        [](const ControlParameters& c) { return static_cast<double>(c.field); },          \
        [](ControlParameters& c, double v) { c.field = static_cast<decltype(c.field)>(v); } \
  }

const std::vector<ControlParameterField>& controlParameterFields() {
  constexpr double kMaxCount = 1e6;
  static const std::vector<ControlParameterField> fields = {
      LPS_CONTROL_FIELD(rpn_proposals, true, true, 1, kMaxCount),
      LPS_CONTROL_FIELD(rpn_nms_iou, false, true, 0, 1),
      LPS_CONTROL_FIELD(rcnn_nms_iou, false, true, 0, 1),
      LPS_CONTROL_FIELD(rcnn_score_threshold, false, true, 0, 1),
      LPS_CONTROL_FIELD(max_detections, true, true, 1, kMaxCount),
      LPS_CONTROL_FIELD(confidence_threshold, false, true, 0, 1),
      LPS_CONTROL_FIELD(overlap_threshold, false, false, 0, 1),
      LPS_CONTROL_FIELD(min_stuff_area, true, false, 0, kMaxCount),
      LPS_CONTROL_FIELD(softmax_threshold, false, false, 0, 1),
      LPS_CONTROL_FIELD(mask_threshold, false, false, 0, 1),
  };
  return fields;
}

#undef LPS_CONTROL_FIELD

const ControlParameterField* findControlParameter(const std::string& name) {
  for (const auto& f : controlParameterFields()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::string checkControlValue(const ControlParameterField& field, double value) {
  if (!std::isfinite(value)) return "must be a finite number";
  if (field.integer && value != std::floor(value)) return "must be an integer";
  if (value < field.min || value > field.max) {
    return "must lie in [" + std::to_string(field.min) + ", " + std::to_string(field.max) + "]";
  }
  return {};
}

}  // namespace lps::inference

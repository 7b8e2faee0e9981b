#pragma once
// The paper's improvement/error map, per point: where the prediction's learning class differs
// from the ground truth it is wrong; with a baseline loaded, points the baseline got wrong and
// the prediction gets right are fixed. Points whose GT class is ignored (or unknown to the
// schema) are left out, as the evaluation drops them; the same rule as the viewer's error mode.

#include <cstdint>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/schema/LabelSchema.h"

namespace lps {

enum class PointError : uint8_t { kIgnored, kCorrect, kWrong, kFixed };

struct PointErrorCounts {
  int64_t ignored = 0, correct = 0, wrong = 0, fixed = 0;
};

struct PointErrorMap {
  std::vector<PointError> points;
  PointErrorCounts counts;
  bool with_baseline = false;  // kFixed is possible
};

// `baseline` may be null. Fails when the label counts differ.
Result<PointErrorMap> classifyPointErrors(const PanopticLabels& gt, const PanopticLabels& pred,
                                          const PanopticLabels* baseline,
                                          const LabelSchema& schema);

struct ErrorMapColours {
  Rgb ignored{70, 70, 70};
  Rgb correct{200, 200, 200};
  Rgb wrong{230, 40, 40};
  Rgb fixed{40, 110, 240};
};

std::vector<Rgb> errorMapColours(const PointErrorMap& map,
                                 const ErrorMapColours& colours = ErrorMapColours());

}  // namespace lps

#include "model/review/PointErrorMap.h"

#include <string>

namespace lps {

Result<PointErrorMap> classifyPointErrors(const PanopticLabels& gt, const PanopticLabels& pred,
                                          const PanopticLabels* baseline,
                                          const LabelSchema& schema) {
  if (pred.size() != gt.size()) {
    return badInput("prediction holds " + std::to_string(pred.size()) + " labels, ground truth " +
                    std::to_string(gt.size()));
  }
  if (baseline && baseline->size() != gt.size()) {
    return badInput("baseline holds " + std::to_string(baseline->size()) +
                    " labels, ground truth " + std::to_string(gt.size()));
  }
  PointErrorMap map;
  map.points.resize(gt.size(), PointError::kIgnored);
  map.with_baseline = baseline != nullptr;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    const int truth = schema.toLearning(gt.semantic(i));
    if (truth < 0 || schema.isIgnored(truth)) {
      ++map.counts.ignored;
      continue;
    }
    const bool pred_right = schema.toLearning(pred.semantic(i)) == truth;
    if (!pred_right) {
      map.points[i] = PointError::kWrong;
      ++map.counts.wrong;
    } else if (baseline && schema.toLearning(baseline->semantic(i)) != truth) {
      map.points[i] = PointError::kFixed;
      ++map.counts.fixed;
    } else {
      map.points[i] = PointError::kCorrect;
      ++map.counts.correct;
    }
  }
  return map;
}

std::vector<Rgb> errorMapColours(const PointErrorMap& map, const ErrorMapColours& colours) {
  std::vector<Rgb> out;
  out.reserve(map.points.size());
  for (PointError e : map.points) {
    switch (e) {
      case PointError::kIgnored:
        out.push_back(colours.ignored);
        break;
      case PointError::kCorrect:
        out.push_back(colours.correct);
        break;
      case PointError::kWrong:
        out.push_back(colours.wrong);
        break;
      case PointError::kFixed:
        out.push_back(colours.fixed);
        break;
    }
  }
  return out;
}

}  // namespace lps

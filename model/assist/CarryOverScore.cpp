#include "model/assist/CarryOverScore.h"

#include "model/annotation/MovingClasses.h"
#include "model/core/Ratio.h"

namespace lps {

Result<CarryOverScore> scoreCarryOver(const PanopticLabels& carried, const PanopticLabels& truth,
                                      const LabelSchema& schema) {
  if (carried.size() != truth.size()) {
    return badInput("carried labels have " + std::to_string(carried.size()) +
                    " points but the ground truth has " + std::to_string(truth.size()));
  }
  const int classes = schema.numLearningClasses();
  std::vector<uint64_t> hit(classes, 0), truth_n(classes, 0), predicted_n(classes, 0),
      truth_static(classes, 0);
  CarryOverScore s;
  s.points = truth.size();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (carried.raw(i) == truth.raw(i)) ++s.same_label;
    const int t = schema.toLearning(truth.semantic(i));
    if (t < 0 || schema.isIgnored(t)) continue;
    const int p = schema.toLearning(carried.semantic(i));
    ++truth_n[t];
    if (!isMovingClass(truth.semantic(i))) ++truth_static[t];
    if (p >= 0 && !schema.isIgnored(p)) ++predicted_n[p];
    if (p == t) ++hit[t];
  }
  s.accuracy = ratioOrZero(s.same_label, s.points);
  double sum = 0, sum_static = 0;
  std::size_t static_classes = 0;
  for (int c : schema.evaluatedClasses()) {
    const uint64_t uni = truth_n[c] + predicted_n[c] - hit[c];
    if (uni == 0) continue;
    const double iou = ratioOrZero(hit[c], uni);
    s.class_iou.emplace_back(schema.learningName(c), iou);
    sum += iou;
    if (truth_static[c] > 0 || truth_n[c] == 0) sum_static += iou, ++static_classes;
  }
  s.miou = ratioOrZero(sum, s.class_iou.size());
  s.miou_static = ratioOrZero(sum_static, static_classes);
  return s;
}

}  // namespace lps

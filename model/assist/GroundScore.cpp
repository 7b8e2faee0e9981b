#include "model/assist/GroundScore.h"

#include <string>

#include "model/core/Ratio.h"

namespace lps {

bool isGroundClass(uint32_t s) {
  return s == 40 || s == 44 || s == 48 || s == 49 || s == 72 || s == 60;
}

bool isUnscoredForGround(uint32_t s) { return s == 70; }

bool isUnlabelledForGround(uint32_t s) { return s == 0 || s == 1; }

double GroundScore::precision() const {
  const uint64_t predicted = true_positives + false_positives;
  return ratioOrZero(true_positives, predicted);
}

double GroundScore::recall() const {
  const uint64_t actual = true_positives + false_negatives;
  return ratioOrZero(true_positives, actual);
}

namespace {
double harmonicMean(double p, double r) { return p + r > 0 ? 2 * p * r / (p + r) : 0.0; }
}  // namespace

double GroundScore::f1() const { return harmonicMean(precision(), recall()); }

double GroundScore::precisionWithoutUnlabelled() const {
  const uint64_t predicted = true_positives + false_positives - unlabelled_positives;
  return ratioOrZero(true_positives, predicted);
}

double GroundScore::f1WithoutUnlabelled() const {
  return harmonicMean(precisionWithoutUnlabelled(), recall());
}

GroundScore& GroundScore::operator+=(const GroundScore& o) {
  true_positives += o.true_positives;
  false_positives += o.false_positives;
  false_negatives += o.false_negatives;
  true_negatives += o.true_negatives;
  unlabelled_positives += o.unlabelled_positives;
  return *this;
}

Result<GroundScore> scoreGround(const std::vector<uint8_t>& is_ground,
                                const PanopticLabels& labels) {
  if (is_ground.size() != labels.size()) {
    return badInput("ground mask has " + std::to_string(is_ground.size()) +
                    " points but the labels have " + std::to_string(labels.size()));
  }
  GroundScore s;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const uint32_t c = labels.semantic(i);
    if (isUnscoredForGround(c)) continue;
    const bool truth = isGroundClass(c), said = is_ground[i] != 0;
    if (truth && said) ++s.true_positives;
    if (!truth && said) ++s.false_positives;
    if (said && isUnlabelledForGround(c)) ++s.unlabelled_positives;
    if (truth && !said) ++s.false_negatives;
    if (!truth && !said) ++s.true_negatives;
  }
  return s;
}

}  // namespace lps

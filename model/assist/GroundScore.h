#pragma once
// How well a ground mask matches labelled ground, by the Patchwork++ paper's protocol: ground =
// road, parking, sidewalk, other-ground, terrain, lane-marking (raw 40, 44, 48, 49, 72, 60);
// vegetation (raw 70) is not scored, since grass and bushes are ground to some and not others.
// Precision, recall and F1 over points, summed over scans. Unlabelled and outlier points (raw 0,
// 1) count as non-ground; Patchwork++'s own evaluation script (url-kaist/patchwork-plusplus,
// python/examples/evaluate_semantickitti.py) leaves them out of the estimate instead, which the
// `...WithoutUnlabelled` figures follow (recall is the same either way).

#include <cstdint>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"

namespace lps {

bool isGroundClass(uint32_t raw_semantic);
bool isUnscoredForGround(uint32_t raw_semantic);
bool isUnlabelledForGround(uint32_t raw_semantic);  // unlabelled (0) or outlier (1)

struct GroundScore {
  uint64_t true_positives = 0;
  uint64_t false_positives = 0;
  uint64_t false_negatives = 0;
  uint64_t true_negatives = 0;
  uint64_t unlabelled_positives = 0;  // of the false positives: unlabelled or outlier points

  double precision() const;
  double recall() const;
  double f1() const;
  double precisionWithoutUnlabelled() const;
  double f1WithoutUnlabelled() const;
  GroundScore& operator+=(const GroundScore& other);
};

// `is_ground` and `labels` must have the same size.
Result<GroundScore> scoreGround(const std::vector<uint8_t>& is_ground,
                                const PanopticLabels& labels);

}  // namespace lps

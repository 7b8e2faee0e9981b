#pragma once
// How well a ground mask matches labelled ground, by the Patchwork++ paper's protocol: ground =
// road, parking, sidewalk, other-ground, terrain, lane-marking (raw 40, 44, 48, 49, 72, 60);
// vegetation (raw 70) is not scored, since grass and bushes are ground to some and not others.
// Precision, recall and F1 over points, summed over scans.

#include <cstdint>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"

namespace lps {

bool isGroundClass(uint32_t raw_semantic);
bool isUnscoredForGround(uint32_t raw_semantic);

struct GroundScore {
  uint64_t true_positives = 0;
  uint64_t false_positives = 0;
  uint64_t false_negatives = 0;
  uint64_t true_negatives = 0;

  double precision() const;
  double recall() const;
  double f1() const;
  GroundScore& operator+=(const GroundScore& other);
};

// `is_ground` and `labels` must have the same size.
Result<GroundScore> scoreGround(const std::vector<uint8_t>& is_ground,
                                const PanopticLabels& labels);

}  // namespace lps

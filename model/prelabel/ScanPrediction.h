#pragma once
// One scan's network output as the pre-labelling layer keeps it: per-point panoptic labels (raw
// ids) and per-point confidence, apart from the labels being edited until the user accepts.

#include <cstddef>
#include <vector>

#include "model/core/PanopticLabels.h"

namespace lps {

struct ScanPrediction {
  PanopticLabels labels;
  std::vector<float> confidence;  // semantic softmax max at the point's pixel, in [0, 1]
  std::vector<float> vote_share;  // share of the kNN votes the label won (may be empty)

  std::size_t size() const { return labels.size(); }
  bool isComplete() const { return confidence.size() == labels.size(); }
};

// Summary used to rank scans by how much an annotator has to check.
struct PredictionUncertainty {
  double mean_confidence = 1.0;
  std::size_t low_confidence_points = 0;  // confidence below the threshold
  double low_confidence_share = 0.0;      // of all points
};

PredictionUncertainty uncertaintyOf(const std::vector<float>& confidence, float threshold);

// 1 for points whose confidence is below `threshold` (the "low confidence only" filter).
std::vector<uint8_t> lowConfidenceMask(const std::vector<float>& confidence, float threshold);

}  // namespace lps

#pragma once
// RangeNet++ kNN post-processing: every point, hidden or not, takes the majority label of the
// k pixels around its own pixel whose range is closest to its own (Gaussian-weighted), ignoring
// neighbours more than `cutoff` metres away. EfficientLPS votes on full panoptic ids.

#include <cstdint>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/projection/RangeImage.h"

namespace lps {

struct KnnBackProjectionOptions {
  int window = 5;            // search window side, odd
  int k = 5;                 // voters
  double sigma = 3.0;        // Gaussian of the window weights (EfficientLPS; RangeNet++ uses 1.0)
  double cutoff = 1.0;       // metres; farther neighbours do not vote
  bool wrap_columns = true;  // look across the 0 / 2pi seam
  int threads = 1;           // bands of rows voted in parallel; results do not depend on it
  LPS_SETTER(setWindow, window)
  LPS_SETTER(setK, k)
  LPS_SETTER(setSigma, sigma)
  LPS_SETTER(setCutoff, cutoff)
  LPS_SETTER(wrapColumns, wrap_columns)
  LPS_SETTER(setThreads, threads)
};

struct BackProjectedLabels {
  std::vector<uint32_t> labels;   // per point; 0 where nobody voted
  std::vector<float> vote_share;  // winner's votes / k, 0 where nobody voted
};

class KnnBackProjector {
 public:
  explicit KnnBackProjector(KnnBackProjectionOptions options = {});
  // `pixel_labels` holds H x W labels of the image's pixels (values at empty pixels are unused).
  BackProjectedLabels project(const RangeImage& image,
                              const std::vector<uint32_t>& pixel_labels) const;
  const std::vector<float>& windowWeights() const { return weights_; }

 private:
  KnnBackProjectionOptions options_;
  std::vector<float> weights_;  // 1 - G per window cell, row-major
};

}  // namespace lps

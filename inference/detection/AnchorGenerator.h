#pragma once
// Anchors of one pyramid level: at every feature cell, one box per aspect ratio of area
// size^2 (size = scale * stride), centred on the cell's centre in input pixels. Order: row, then
// column, then ratio, the order in which the RPN's A x H x W outputs are flattened.

#include <torch/types.h>

#include <vector>

#include "model/core/ChainedSetter.h"

namespace lps::inference {

struct AnchorOptions {
  double scale = 8.0;  // official EfficientLPS: sizes 32..256 at strides 4..32
  std::vector<double> ratios = {0.5, 1.0, 2.0};  // height / width
  std::vector<int> strides = {4, 8, 16, 32};
  LPS_SETTER(setScale, scale)
  LPS_SETTER(setRatios, ratios)
  LPS_SETTER(setStrides, strides)
  int anchorsPerCell() const { return static_cast<int>(ratios.size()); }
};

// A x 4 boxes centred on (0, 0).
torch::Tensor cellAnchors(double size, const std::vector<double>& ratios);
// (H * W * A) x 4 anchors of a level with the given feature size.
torch::Tensor levelAnchors(const AnchorOptions& options, int level, int64_t height, int64_t width);

}  // namespace lps::inference

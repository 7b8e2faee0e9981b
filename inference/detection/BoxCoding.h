#pragma once
// Boxes are x1, y1, x2, y2 in input-image pixels. Deltas are the Faster R-CNN parametrisation
// (dx, dy, dw, dh) relative to a reference box, normalised by per-coordinate means and stds
// (RPN: 0 / 1; box head: 0 / 0.1, 0.1, 0.2, 0.2 as EfficientLPS's official config).

#include <torch/types.h>

#include <array>

#include "model/core/ChainedSetter.h"

namespace lps::inference {

struct BoxCoder {
  std::array<double, 4> means{0, 0, 0, 0};
  std::array<double, 4> stds{1, 1, 1, 1};
  double max_log_scale = 4.135166556742356;  // log(1000 / 16): no box grows beyond that

  LPS_SETTER(setStds, stds)
  // N x 4 deltas that turn `reference` into `target`.
  torch::Tensor encode(const torch::Tensor& reference, const torch::Tensor& target) const;
  // N x 4 boxes from reference boxes and N x 4 deltas.
  torch::Tensor decode(const torch::Tensor& reference, const torch::Tensor& deltas) const;
};

// Clamp N x 4 boxes into a height x width image.
torch::Tensor clipBoxes(const torch::Tensor& boxes, int64_t height, int64_t width);

// N x M intersection over union.
torch::Tensor boxIou(const torch::Tensor& a, const torch::Tensor& b);
torch::Tensor boxArea(const torch::Tensor& boxes);

}  // namespace lps::inference

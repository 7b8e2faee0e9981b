#pragma once
// EfficientPS mismatch-correction module: two 3x3 separable convs, then a bilinear resize to the
// neighbouring scale. The semantic head uses it upwards (top-down aggregation) and downwards
// (bottom-up path augmentation).

#include <torch/nn.h>

#include "inference/nn/ConvBnAct.h"

namespace lps::inference {

class MismatchCorrectionImpl : public torch::nn::Module {
 public:
  MismatchCorrectionImpl(int64_t in_channels, int64_t out_channels);
  // Output has x's features at the spatial size of `target`.
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& target);

  SeparableConv first{nullptr};
  SeparableConv second{nullptr};
};
TORCH_MODULE(MismatchCorrection);

}  // namespace lps::inference

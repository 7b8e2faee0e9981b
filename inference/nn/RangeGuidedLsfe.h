#pragma once
// RLSFE: a range-guided depth-wise atrous separable conv (256 filters, D_max 3) followed by two
// 3x3 separable convs of 128 filters. With range guidance off it is EfficientPS's plain LSFE
// (the first conv a plain 3x3 separable conv).

#include <torch/nn.h>

#include "inference/nn/ConvBnAct.h"
#include "inference/nn/RangeGuidedSeparableConv.h"

namespace lps::inference {

struct LsfeOptions {
  LsfeOptions(int64_t in, int64_t guide) : in_channels_(in), guide_channels_(guide) {}
  TORCH_ARG(int64_t, in_channels);
  TORCH_ARG(int64_t, guide_channels);
  TORCH_ARG(int64_t, channels) = 256;
  TORCH_ARG(int64_t, out_channels) = 128;
  TORCH_ARG(double, max_dilation) = 3.0;
  TORCH_ARG(bool, range_guided) = true;
};

class RangeGuidedLsfeImpl : public torch::nn::Module {
 public:
  explicit RangeGuidedLsfeImpl(const LsfeOptions& options);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& guide);

  RangeGuidedSeparableConv guided{nullptr};
  SeparableConv plain{nullptr};
  SeparableConv reduce_first{nullptr};
  SeparableConv reduce_second{nullptr};
};
TORCH_MODULE(RangeGuidedLsfe);

}  // namespace lps::inference

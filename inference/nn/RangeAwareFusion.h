#pragma once
// Range-aware FPN fusion of one scale: G = two 3x3 conv over concat(R_s, P_s),
// w = sigmoid(1x1 conv(G)), RP_s = w * G + (1 - w) * P_s. The paper's ablation alternatives
// (none, additive, concatenative) are the other modes.

#include <torch/nn.h>

#include "inference/EfficientLpsConfig.h"
#include "inference/nn/ConvBnAct.h"

namespace lps::inference {

struct RangeAwareFusionOptions {
  RangeAwareFusionOptions(int64_t fpn, int64_t range)
      : fpn_channels_(fpn), range_channels_(range) {}
  TORCH_ARG(int64_t, fpn_channels);
  TORCH_ARG(int64_t, range_channels);
  TORCH_ARG(RangeFusionMode, mode) = RangeFusionMode::kFusion;
};

class RangeAwareFusionImpl : public torch::nn::Module {
 public:
  explicit RangeAwareFusionImpl(const RangeAwareFusionOptions& options);
  // P_s: B x F x h x w, R_s: B x Cr x h x w -> RP_s: B x F x h x w.
  torch::Tensor forward(const torch::Tensor& p, const torch::Tensor& r);

  RangeAwareFusionOptions options;
  ConvBnAct expand{nullptr};      // additive
  ConvBnAct fuse_first{nullptr};  // concatenative, fusion
  ConvBnAct fuse_second{nullptr};
  torch::nn::Conv2d weight{nullptr};  // fusion
};
TORCH_MODULE(RangeAwareFusion);

}  // namespace lps::inference

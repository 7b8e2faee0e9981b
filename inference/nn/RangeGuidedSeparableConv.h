#pragma once
// Range-guided depth-wise atrous separable convolution: a 3x3 conv over the range encoder
// features gives every pixel its own dilation in [1, D_max]; the 3x3 neighbours at that dilation
// are sampled bilinearly (zero outside the image), weighted depth-wise, then mixed point-wise.
// BN + LeakyReLU follow the depth-wise and the point-wise step, as in a separable conv.

#include <torch/nn.h>

#include "inference/nn/ConvBnAct.h"

namespace lps::inference {

struct RangeGuidedConvOptions {
  RangeGuidedConvOptions(int64_t in, int64_t out, int64_t guide)
      : in_channels_(in), out_channels_(out), guide_channels_(guide) {}
  TORCH_ARG(int64_t, in_channels);
  TORCH_ARG(int64_t, out_channels);
  TORCH_ARG(int64_t, guide_channels);
  TORCH_ARG(double, max_dilation) = 3.0;
};

// Depth-wise 3x3 at a per-pixel dilation: x B x C x H x W, dilation B x 1 x H x W (pixels),
// weight C x 3 x 3. With a constant integer dilation d this equals a depth-wise conv with
// dilation d and padding d.
torch::Tensor depthwiseAtPixelDilation(const torch::Tensor& x, const torch::Tensor& dilation,
                                       const torch::Tensor& weight);

class RangeGuidedSeparableConvImpl : public torch::nn::Module {
 public:
  explicit RangeGuidedSeparableConvImpl(const RangeGuidedConvOptions& options);
  // Per-pixel dilation from the guide (range encoder features at x's resolution).
  torch::Tensor dilation(const torch::Tensor& guide);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& guide);

  RangeGuidedConvOptions options;
  torch::nn::Conv2d offset{nullptr};
  torch::Tensor depthwise_weight;  // C x 1 x 3 x 3, the layout of a depth-wise Conv2d
  torch::nn::BatchNorm2d depthwise_bn{nullptr};
  ConvBnAct pointwise{nullptr};
};
TORCH_MODULE(RangeGuidedSeparableConv);

}  // namespace lps::inference

#pragma once
// Mask R-CNN mask head: 14x14 RoIAlign features -> 3x3 convs (BN + LeakyReLU) -> 2x2 transposed
// conv to 28x28 -> one mask logit map per thing class.

#include <torch/nn.h>

namespace lps::inference {

struct MaskHeadOptions {
  MaskHeadOptions(int64_t in, int64_t things) : in_channels_(in), num_things_(things) {}
  TORCH_ARG(int64_t, in_channels);
  TORCH_ARG(int64_t, num_things);
  TORCH_ARG(int64_t, channels) = 256;
  TORCH_ARG(int64_t, convs) = 4;
};

class MaskHeadImpl : public torch::nn::Module {
 public:
  explicit MaskHeadImpl(const MaskHeadOptions& options);
  // R x C x 14 x 14 -> R x things x 28 x 28 logits.
  torch::Tensor forward(const torch::Tensor& roi_features);

  torch::nn::Sequential convs{nullptr};
  torch::nn::ConvTranspose2d upsample{nullptr};
  torch::nn::Conv2d predictor{nullptr};
};
TORCH_MODULE(MaskHead);

}  // namespace lps::inference

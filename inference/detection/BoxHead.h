#pragma once
// Mask R-CNN box head: 7x7 RoIAlign features -> two fully connected layers (LeakyReLU) -> class
// scores (background + things) and per-thing-class box deltas.

#include <torch/nn.h>

namespace lps::inference {

struct BoxHeadOptions {
  BoxHeadOptions(int64_t in, int64_t things) : in_channels_(in), num_things_(things) {}
  TORCH_ARG(int64_t, in_channels);
  TORCH_ARG(int64_t, num_things);
  TORCH_ARG(int64_t, roi_size) = 7;
  TORCH_ARG(int64_t, hidden) = 1024;
};

struct BoxHeadOutput {
  torch::Tensor class_logits;  // R x (1 + things), column 0 background
  torch::Tensor deltas;        // R x things x 4
};

class BoxHeadImpl : public torch::nn::Module {
 public:
  explicit BoxHeadImpl(const BoxHeadOptions& options);
  BoxHeadOutput forward(const torch::Tensor& roi_features);

  BoxHeadOptions options;
  torch::nn::Linear fc1{nullptr}, fc2{nullptr}, classifier{nullptr}, regressor{nullptr};
};
TORCH_MODULE(BoxHead);

}  // namespace lps::inference

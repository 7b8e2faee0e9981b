#pragma once
// The network's basic layer: convolution without bias, BatchNorm (the paper's iABN) and
// LeakyReLU(0.01). Padding keeps the spatial size at stride 1 for any dilation.

#include <torch/nn.h>

namespace lps::inference {

constexpr double kLeakySlope = 0.01;

struct ConvBnActOptions {
  ConvBnActOptions(int64_t in, int64_t out, int64_t kernel)
      : in_channels_(in), out_channels_(out), kernel_(kernel) {}
  TORCH_ARG(int64_t, in_channels);
  TORCH_ARG(int64_t, out_channels);
  TORCH_ARG(int64_t, kernel);
  TORCH_ARG(int64_t, stride) = 1;
  TORCH_ARG(int64_t, dilation_h) = 1;
  TORCH_ARG(int64_t, dilation_w) = 1;
  TORCH_ARG(int64_t, groups) = 1;
  TORCH_ARG(bool, activation) = true;
};

class ConvBnActImpl : public torch::nn::Module {
 public:
  explicit ConvBnActImpl(const ConvBnActOptions& options);
  torch::Tensor forward(const torch::Tensor& x);

  ConvBnActOptions options;
  torch::nn::Conv2d conv{nullptr};
  torch::nn::BatchNorm2d bn{nullptr};
};
TORCH_MODULE(ConvBnAct);

torch::Tensor leakyRelu(const torch::Tensor& x);

// Depth-wise k x k (dilated per axis) then point-wise 1x1, each with BN + LeakyReLU.
struct SeparableConvOptions {
  SeparableConvOptions(int64_t in, int64_t out) : in_channels_(in), out_channels_(out) {}
  TORCH_ARG(int64_t, in_channels);
  TORCH_ARG(int64_t, out_channels);
  TORCH_ARG(int64_t, kernel) = 3;
  TORCH_ARG(int64_t, dilation_h) = 1;
  TORCH_ARG(int64_t, dilation_w) = 1;
};

class SeparableConvImpl : public torch::nn::Module {
 public:
  explicit SeparableConvImpl(const SeparableConvOptions& options);
  torch::Tensor forward(const torch::Tensor& x);

  ConvBnAct depthwise{nullptr};
  ConvBnAct pointwise{nullptr};
};
TORCH_MODULE(SeparableConv);

}  // namespace lps::inference

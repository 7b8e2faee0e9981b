#include "inference/nn/ConvBnAct.h"

namespace lps::inference {

torch::Tensor leakyRelu(const torch::Tensor& x) {
  return torch::nn::functional::leaky_relu(
      x, torch::nn::functional::LeakyReLUFuncOptions().negative_slope(kLeakySlope));
}

ConvBnActImpl::ConvBnActImpl(const ConvBnActOptions& o) : options(o) {
  const int64_t pad_h = o.dilation_h() * (o.kernel() - 1) / 2;
  const int64_t pad_w = o.dilation_w() * (o.kernel() - 1) / 2;
  conv = register_module(
      "conv",
      torch::nn::Conv2d(torch::nn::Conv2dOptions(o.in_channels(), o.out_channels(), o.kernel())
                            .stride(o.stride())
                            .padding({pad_h, pad_w})
                            .dilation({o.dilation_h(), o.dilation_w()})
                            .groups(o.groups())
                            .bias(false)));
  bn = register_module("bn", torch::nn::BatchNorm2d(o.out_channels()));
}

torch::Tensor ConvBnActImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = bn(conv(x));
  return options.activation() ? leakyRelu(y) : y;
}

SeparableConvImpl::SeparableConvImpl(const SeparableConvOptions& o) {
  depthwise = register_module(
      "depthwise", ConvBnAct(ConvBnActOptions(o.in_channels(), o.in_channels(), o.kernel())
                                 .dilation_h(o.dilation_h())
                                 .dilation_w(o.dilation_w())
                                 .groups(o.in_channels())));
  pointwise = register_module("pointwise",
                              ConvBnAct(ConvBnActOptions(o.in_channels(), o.out_channels(), 1)));
}

torch::Tensor SeparableConvImpl::forward(const torch::Tensor& x) { return pointwise(depthwise(x)); }

}  // namespace lps::inference

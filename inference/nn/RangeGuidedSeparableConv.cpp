#include "inference/nn/RangeGuidedSeparableConv.h"

namespace lps::inference {

namespace F = torch::nn::functional;

torch::Tensor depthwiseAtPixelDilation(const torch::Tensor& x, const torch::Tensor& dilation,
                                       const torch::Tensor& weight) {
  const int64_t b = x.size(0), c = x.size(1), h = x.size(2), w = x.size(3);
  auto opts = x.options();
  torch::Tensor ys = torch::arange(h, opts).view({1, h, 1});
  torch::Tensor xs = torch::arange(w, opts).view({1, 1, w});
  torch::Tensor d = dilation.view({b, h, w});
  std::vector<torch::Tensor> grids;
  grids.reserve(9);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      // grid_sample's normalised coordinates with align_corners = false: pixel p -> (2p+1)/n - 1.
      torch::Tensor py = (2 * (ys + dy * d) + 1) / static_cast<double>(h) - 1;
      torch::Tensor px = (2 * (xs + dx * d) + 1) / static_cast<double>(w) - 1;
      grids.push_back(torch::stack({px.expand({b, h, w}), py.expand({b, h, w})}, -1));
    }
  }
  torch::Tensor grid = torch::cat(grids, 1);  // B x 9H x W x 2
  torch::Tensor samples = F::grid_sample(x, grid,
                                         F::GridSampleFuncOptions()
                                             .mode(torch::kBilinear)
                                             .padding_mode(torch::kZeros)
                                             .align_corners(false));
  samples = samples.view({b, c, 9, h, w});
  return (samples * weight.reshape({1, c, 9, 1, 1})).sum(2);
}

RangeGuidedSeparableConvImpl::RangeGuidedSeparableConvImpl(const RangeGuidedConvOptions& o)
    : options(o) {
  offset = register_module(
      "offset", torch::nn::Conv2d(torch::nn::Conv2dOptions(o.guide_channels(), 1, 3).padding(1)));
  depthwise_weight =
      register_parameter("depthwise_weight", torch::empty({o.in_channels(), 1, 3, 3}));
  torch::nn::init::xavier_uniform_(depthwise_weight);
  depthwise_bn = register_module("depthwise_bn", torch::nn::BatchNorm2d(o.in_channels()));
  pointwise = register_module("pointwise",
                              ConvBnAct(ConvBnActOptions(o.in_channels(), o.out_channels(), 1)));
}

torch::Tensor RangeGuidedSeparableConvImpl::dilation(const torch::Tensor& guide) {
  return 1.0 + (options.max_dilation() - 1.0) * torch::sigmoid(offset(guide));
}

torch::Tensor RangeGuidedSeparableConvImpl::forward(const torch::Tensor& x,
                                                    const torch::Tensor& guide) {
  torch::Tensor y = depthwiseAtPixelDilation(x, dilation(guide), depthwise_weight);
  return pointwise(leakyRelu(depthwise_bn(y)));
}

}  // namespace lps::inference

#include "inference/nn/RangeAwareFusion.h"

namespace lps::inference {

RangeAwareFusionImpl::RangeAwareFusionImpl(const RangeAwareFusionOptions& o) : options(o) {
  const int64_t f = o.fpn_channels();
  switch (o.mode()) {
    case RangeFusionMode::kNone:
      break;
    case RangeFusionMode::kAdditive:
      expand = register_module("expand", ConvBnAct(ConvBnActOptions(o.range_channels(), f, 1)));
      break;
    case RangeFusionMode::kFusion:
      weight = register_module("weight",
                               torch::nn::Conv2d(torch::nn::Conv2dOptions(f, f, 1).bias(true)));
      [[fallthrough]];
    case RangeFusionMode::kConcatenative:
      fuse_first =
          register_module("fuse_first", ConvBnAct(ConvBnActOptions(f + o.range_channels(), f, 3)));
      fuse_second = register_module("fuse_second", ConvBnAct(ConvBnActOptions(f, f, 3)));
      break;
  }
}

torch::Tensor RangeAwareFusionImpl::forward(const torch::Tensor& p, const torch::Tensor& r) {
  switch (options.mode()) {
    case RangeFusionMode::kNone:
      return p;
    case RangeFusionMode::kAdditive:
      return p + expand(r);
    case RangeFusionMode::kConcatenative:
      return fuse_second(fuse_first(torch::cat({r, p}, 1)));
    case RangeFusionMode::kFusion: {
      torch::Tensor g = fuse_second(fuse_first(torch::cat({r, p}, 1)));
      torch::Tensor w = torch::sigmoid(weight(g));
      return w * g + (1 - w) * p;
    }
  }
  return p;
}

}  // namespace lps::inference

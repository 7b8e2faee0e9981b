#include "inference/nn/RangeGuidedLsfe.h"

namespace lps::inference {

RangeGuidedLsfeImpl::RangeGuidedLsfeImpl(const LsfeOptions& o) {
  if (o.range_guided()) {
    guided = register_module(
        "guided", RangeGuidedSeparableConv(
                      RangeGuidedConvOptions(o.in_channels(), o.channels(), o.guide_channels())
                          .max_dilation(o.max_dilation())));
  } else {
    plain = register_module("plain",
                            SeparableConv(SeparableConvOptions(o.in_channels(), o.channels())));
  }
  reduce_first = register_module(
      "reduce_first", SeparableConv(SeparableConvOptions(o.channels(), o.out_channels())));
  reduce_second = register_module(
      "reduce_second", SeparableConv(SeparableConvOptions(o.out_channels(), o.out_channels())));
}

torch::Tensor RangeGuidedLsfeImpl::forward(const torch::Tensor& x, const torch::Tensor& guide) {
  torch::Tensor y = guided ? guided(x, guide) : plain(x);
  return reduce_second(reduce_first(y));
}

}  // namespace lps::inference

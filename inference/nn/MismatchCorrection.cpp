#include "inference/nn/MismatchCorrection.h"

#include "inference/nn/TwoWayFpn.h"

namespace lps::inference {

MismatchCorrectionImpl::MismatchCorrectionImpl(int64_t in_channels, int64_t out_channels) {
  first = register_module("first", SeparableConv(SeparableConvOptions(in_channels, out_channels)));
  second =
      register_module("second", SeparableConv(SeparableConvOptions(out_channels, out_channels)));
}

torch::Tensor MismatchCorrectionImpl::forward(const torch::Tensor& x, const torch::Tensor& target) {
  return resizeLike(second(first(x)), target);
}

}  // namespace lps::inference

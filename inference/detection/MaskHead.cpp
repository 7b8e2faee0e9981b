#include "inference/detection/MaskHead.h"

#include "inference/nn/ConvBnAct.h"

namespace lps::inference {

MaskHeadImpl::MaskHeadImpl(const MaskHeadOptions& o) {
  convs = register_module("convs", torch::nn::Sequential());
  int64_t in = o.in_channels();
  for (int64_t i = 0; i < o.convs(); ++i) {
    convs->push_back(ConvBnAct(ConvBnActOptions(in, o.channels(), 3)));
    in = o.channels();
  }
  upsample = register_module(
      "upsample",
      torch::nn::ConvTranspose2d(torch::nn::ConvTranspose2dOptions(in, o.channels(), 2).stride(2)));
  predictor = register_module(
      "predictor", torch::nn::Conv2d(torch::nn::Conv2dOptions(o.channels(), o.num_things(), 1)));
}

torch::Tensor MaskHeadImpl::forward(const torch::Tensor& roi_features) {
  torch::Tensor x = convs->size() ? convs->forward(roi_features) : roi_features;
  return predictor(leakyRelu(upsample(x)));
}

}  // namespace lps::inference

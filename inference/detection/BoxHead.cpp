#include "inference/detection/BoxHead.h"

#include "inference/nn/ConvBnAct.h"

namespace lps::inference {

BoxHeadImpl::BoxHeadImpl(const BoxHeadOptions& o) : options(o) {
  const int64_t flat = o.in_channels() * o.roi_size() * o.roi_size();
  fc1 = register_module("fc1", torch::nn::Linear(flat, o.hidden()));
  fc2 = register_module("fc2", torch::nn::Linear(o.hidden(), o.hidden()));
  classifier = register_module("classifier", torch::nn::Linear(o.hidden(), 1 + o.num_things()));
  regressor = register_module("regressor", torch::nn::Linear(o.hidden(), 4 * o.num_things()));
}

BoxHeadOutput BoxHeadImpl::forward(const torch::Tensor& roi_features) {
  torch::Tensor x = leakyRelu(fc1(roi_features.flatten(1)));
  x = leakyRelu(fc2(x));
  return {classifier(x), regressor(x).view({-1, options.num_things(), 4})};
}

}  // namespace lps::inference

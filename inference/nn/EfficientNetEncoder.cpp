#include "inference/nn/EfficientNetEncoder.h"

#include <algorithm>
#include <cmath>

namespace lps::inference {

const std::vector<EfficientNetStage>& efficientNetB0Stages() {
  static const std::vector<EfficientNetStage> stages = {
      {1, 3, 1, 16, 1},  {6, 3, 2, 24, 2},  {6, 5, 2, 40, 2}, {6, 3, 2, 80, 3},
      {6, 5, 1, 112, 3}, {6, 5, 2, 192, 4}, {6, 3, 1, 320, 1}};
  return stages;
}

int64_t roundFilters(int channels, double width) {
  const int divisor = 8;
  const double scaled = channels * width;
  int64_t rounded =
      std::max<int64_t>(divisor, static_cast<int64_t>(scaled + divisor / 2.0) / divisor * divisor);
  if (rounded < 0.9 * scaled) rounded += divisor;
  return rounded;
}

int64_t roundRepeats(int repeats, double depth) {
  return static_cast<int64_t>(std::ceil(depth * repeats));
}

MbConvBlockImpl::MbConvBlockImpl(int64_t in, int64_t out, int expand, int kernel, int stride) {
  const int64_t hidden = in * expand;
  if (expand != 1) {
    expand_conv = register_module("expand", ConvBnAct(ConvBnActOptions(in, hidden, 1)));
  }
  depthwise = register_module(
      "depthwise",
      ConvBnAct(ConvBnActOptions(hidden, hidden, kernel).stride(stride).groups(hidden)));
  project =
      register_module("project", ConvBnAct(ConvBnActOptions(hidden, out, 1).activation(false)));
  residual = stride == 1 && in == out;
}

torch::Tensor MbConvBlockImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = expand_conv ? expand_conv(x) : x;
  y = project(depthwise(y));
  return residual ? y + x : y;
}

EfficientNetEncoderImpl::EfficientNetEncoderImpl(const EfficientNetOptions& o) {
  const int64_t stem_channels = roundFilters(kEfficientNetStemChannels, o.width());
  stem = register_module("stem",
                         ConvBnAct(ConvBnActOptions(o.in_channels(), stem_channels, 3).stride(2)));
  stages = register_module("stages", torch::nn::ModuleList());
  int64_t in = stem_channels;
  const auto& table = efficientNetB0Stages();
  std::vector<int64_t> stage_channels;
  for (const EfficientNetStage& s : table) {
    const int64_t out = roundFilters(s.channels, o.width());
    torch::nn::Sequential stage;
    for (int64_t r = 0; r < roundRepeats(s.repeats, o.depth()); ++r) {
      stage->push_back(MbConvBlock(in, out, s.expand, s.kernel, r == 0 ? s.stride : 1));
      in = out;
    }
    stages->push_back(stage);
    stage_channels.push_back(out);
  }
  const int64_t head_channels = roundFilters(kEfficientNetHeadChannels, o.width());
  head = register_module("head", ConvBnAct(ConvBnActOptions(in, head_channels, 1)));
  output_channels_ = {stage_channels[1], stage_channels[2], stage_channels[4], head_channels};
}

std::vector<torch::Tensor> EfficientNetEncoderImpl::forward(const torch::Tensor& x) {
  std::vector<torch::Tensor> outputs;
  torch::Tensor y = stem(x);
  for (size_t i = 0; i < stages->size(); ++i) {
    y = stages[i]->as<torch::nn::Sequential>()->forward(y);
    if (i == 1 || i == 2 || i == 4) outputs.push_back(y);  // x4, x8, x16
  }
  outputs.push_back(head(y));  // x32
  return outputs;
}

int64_t EfficientNetEncoderImpl::blockCount() const {
  int64_t n = 0;
  for (const auto& stage : *stages) n += static_cast<int64_t>(stage->children().size());
  return n;
}

}  // namespace lps::inference

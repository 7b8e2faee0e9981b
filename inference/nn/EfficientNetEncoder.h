#pragma once
// EfficientNet encoder without squeeze-and-excitation, BN + LeakyReLU throughout, scaled from
// the B0 table by a width and a depth multiplier. Returns the features at x4, x8, x16 and x32
// (after stages 2, 3, 5 and the 1x1 head), as EfficientLPS taps them.

#include <torch/nn.h>

#include <array>
#include <vector>

#include "inference/nn/ConvBnAct.h"

namespace lps::inference {

// One row of the B0 table: expand ratio, kernel, stride, output channels, repeats.
struct EfficientNetStage {
  int expand;
  int kernel;
  int stride;
  int channels;
  int repeats;
};
const std::vector<EfficientNetStage>& efficientNetB0Stages();
constexpr int kEfficientNetStemChannels = 32;
constexpr int kEfficientNetHeadChannels = 1280;

// Channels scaled by `width`, rounded to a multiple of 8, never more than 10% below.
int64_t roundFilters(int channels, double width);
int64_t roundRepeats(int repeats, double depth);

struct EfficientNetOptions {
  EfficientNetOptions(int64_t in, double width, double depth)
      : in_channels_(in), width_(width), depth_(depth) {}
  TORCH_ARG(int64_t, in_channels);
  TORCH_ARG(double, width);
  TORCH_ARG(double, depth);
};

// Inverted residual block without SE: 1x1 expand, depth-wise k x k, 1x1 linear projection.
class MbConvBlockImpl : public torch::nn::Module {
 public:
  MbConvBlockImpl(int64_t in, int64_t out, int expand, int kernel, int stride);
  torch::Tensor forward(const torch::Tensor& x);

  ConvBnAct expand_conv{nullptr};
  ConvBnAct depthwise{nullptr};
  ConvBnAct project{nullptr};
  bool residual = false;
};
TORCH_MODULE(MbConvBlock);

class EfficientNetEncoderImpl : public torch::nn::Module {
 public:
  explicit EfficientNetEncoderImpl(const EfficientNetOptions& options);
  // x4, x8, x16, x32 features.
  std::vector<torch::Tensor> forward(const torch::Tensor& x);
  // Channels of the four outputs.
  const std::array<int64_t, 4>& outputChannels() const { return output_channels_; }
  int64_t blockCount() const;

  ConvBnAct stem{nullptr};
  torch::nn::ModuleList stages{nullptr};
  ConvBnAct head{nullptr};

 private:
  std::array<int64_t, 4> output_channels_{};
};
TORCH_MODULE(EfficientNetEncoder);

}  // namespace lps::inference

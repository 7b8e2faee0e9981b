#pragma once
// EfficientPS 2-way FPN: a top-down and a bottom-up branch over the x4..x32 encoder features,
// summed per scale and passed through a standard 3x3 conv (not separable, as EfficientLPS does)
// to give P4, P8, P16, P32.

#include <torch/nn.h>

#include <array>
#include <vector>

#include "inference/nn/ConvBnAct.h"

namespace lps::inference {

using PyramidChannels = std::array<int64_t, 4>;

struct TwoWayFpnOptions {
  TwoWayFpnOptions(PyramidChannels in, int64_t out) : in_channels_(in), out_channels_(out) {}
  TORCH_ARG(PyramidChannels, in_channels);
  TORCH_ARG(int64_t, out_channels) = 256;
};

// Bilinear resize of x to the spatial size of `like`.
torch::Tensor resizeLike(const torch::Tensor& x, const torch::Tensor& like);

class TwoWayFpnImpl : public torch::nn::Module {
 public:
  explicit TwoWayFpnImpl(const TwoWayFpnOptions& options);
  std::vector<torch::Tensor> forward(const std::vector<torch::Tensor>& features);

  torch::nn::ModuleList top_down_lateral{nullptr};
  torch::nn::ModuleList bottom_up_lateral{nullptr};
  torch::nn::ModuleList output{nullptr};
};
TORCH_MODULE(TwoWayFpn);

}  // namespace lps::inference

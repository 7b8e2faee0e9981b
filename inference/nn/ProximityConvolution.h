#pragma once
// Proximity convolution module (PCM): for every pixel, the k = kernel^2 pixels of a
// search x search grid whose range is closest to the centre's (the centre itself first, then
// ascending range difference) are gathered and weighted by a learned kernel^2 kernel, followed by
// BN + LeakyReLU. Empty pixels (range 0) are never chosen before a real neighbour and add
// nothing when chosen; an empty centre falls back to the regular kernel x kernel grid, so there
// the module acts as a plain convolution.

#include <torch/nn.h>

namespace lps::inference {

struct ProximityConvOptions {
  ProximityConvOptions(int64_t in, int64_t out) : in_channels_(in), out_channels_(out) {}
  TORCH_ARG(int64_t, in_channels);
  TORCH_ARG(int64_t, out_channels);
  TORCH_ARG(int64_t, search_grid) = 5;  // paper's best: 5 x 5 search, 3 x 3 kernel
  TORCH_ARG(int64_t, kernel) = 3;
};

// Selected neighbours of every pixel: flat pixel index (y * W + x) and 1/0 validity, both
// B x k x (H*W), in kernel order.
struct ProximityNeighbours {
  torch::Tensor pixel;
  torch::Tensor valid;
};

// `range`: B x 1 x H x W metres, 0 = empty pixel.
ProximityNeighbours findProximityNeighbours(const torch::Tensor& range, int64_t search_grid,
                                            int64_t kernel);

// B x C x k x (H*W): the features of each pixel's sorted neighbours, zero for invalid ones.
torch::Tensor gatherProximityNeighbours(const torch::Tensor& x, const ProximityNeighbours& n);

class ProximityConvolutionImpl : public torch::nn::Module {
 public:
  explicit ProximityConvolutionImpl(const ProximityConvOptions& options);
  // Proximity convolution only (no BN/activation), as a convolution would return.
  torch::Tensor convolve(const torch::Tensor& x, const torch::Tensor& range);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& range);

  ProximityConvOptions options;
  torch::Tensor weight;  // out x in x kernel x kernel; neighbour j uses kernel cell j (row-major)
  torch::nn::BatchNorm2d bn{nullptr};
};
TORCH_MODULE(ProximityConvolution);

}  // namespace lps::inference

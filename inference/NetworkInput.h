#pragma once
// The network's input for one range image, made the same way for prediction and training:
// channels normalised with the weights file's mean/std (empty pixels 0 after normalisation),
// bilinearly resized to the network size; range (for the proximity convolution) and labels
// resized nearest.

#include <torch/types.h>

#include <array>
#include <vector>

#include "model/projection/RangeImage.h"

namespace lps::inference {

struct NetworkInput {
  torch::Tensor input;     // 1 x 5 x ih x iw
  torch::Tensor range;     // 1 x 1 x ih x iw metres, 0 where empty
  torch::Tensor occupied;  // 1 x 1 x h x w bool at the range image's own size
};

NetworkInput makeNetworkInput(const RangeImage& image, const std::array<float, 5>& mean,
                              const std::array<float, 5>& stdev, int64_t input_height,
                              int64_t input_width);

// Resize of a B x C x H x W tensor (no-op at the same size).
torch::Tensor resizeImage(const torch::Tensor& x, int64_t height, int64_t width, bool nearest);

// H x W int64 tensor from per-pixel values, resized nearest to the network size.
torch::Tensor labelImage(const std::vector<int64_t>& values, int64_t height, int64_t width,
                         int64_t input_height, int64_t input_width);

}  // namespace lps::inference

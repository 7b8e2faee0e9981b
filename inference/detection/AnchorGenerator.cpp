#include "inference/detection/AnchorGenerator.h"

#include <torch/torch.h>

#include <cmath>

namespace lps::inference {

torch::Tensor cellAnchors(double size, const std::vector<double>& ratios) {
  std::vector<float> values;
  for (double r : ratios) {
    const double w = size / std::sqrt(r), h = size * std::sqrt(r);
    values.insert(values.end(), {static_cast<float>(-w / 2), static_cast<float>(-h / 2),
                                 static_cast<float>(w / 2), static_cast<float>(h / 2)});
  }
  return torch::tensor(values).view({static_cast<int64_t>(ratios.size()), 4});
}

torch::Tensor levelAnchors(const AnchorOptions& options, int level, int64_t height, int64_t width) {
  const double stride = options.strides.at(level);
  torch::Tensor base = cellAnchors(options.scale * stride, options.ratios);
  torch::Tensor cy = (torch::arange(height, torch::kFloat) + 0.5) * stride;
  torch::Tensor cx = (torch::arange(width, torch::kFloat) + 0.5) * stride;
  auto grid = torch::meshgrid({cy, cx}, "ij");
  torch::Tensor y = grid[0].reshape({-1, 1});
  torch::Tensor x = grid[1].reshape({-1, 1});
  torch::Tensor shifts = torch::cat({x, y, x, y}, 1);  // HW x 4
  return (shifts.unsqueeze(1) + base.unsqueeze(0)).reshape({-1, 4});
}

}  // namespace lps::inference

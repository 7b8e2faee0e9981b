#include "inference/NetworkInput.h"

#include <torch/torch.h>

namespace lps::inference {

namespace F = torch::nn::functional;

torch::Tensor resizeImage(const torch::Tensor& x, int64_t h, int64_t w, bool nearest) {
  if (x.size(2) == h && x.size(3) == w) return x;
  auto o = F::InterpolateFuncOptions().size(std::vector<int64_t>{h, w});
  if (nearest) {
    o.mode(torch::kNearest);
  } else {
    o.mode(torch::kBilinear).align_corners(false);
  }
  return F::interpolate(x, o);
}

NetworkInput makeNetworkInput(const RangeImage& image, const std::array<float, 5>& mean,
                              const std::array<float, 5>& stdev, int64_t ih, int64_t iw) {
  const int64_t h = image.height(), w = image.width();
  const torch::Tensor raw = torch::from_blob(const_cast<float*>(image.channels().data()),
                                             {1, kRangeImageChannels, h, w}, torch::kFloat)
                                .clone();
  const torch::Tensor range = raw.slice(1, 0, 1);
  NetworkInput out;
  out.occupied = range > 0;
  const auto m = torch::tensor(std::vector<float>(mean.begin(), mean.end())).view({1, -1, 1, 1});
  const auto s = torch::tensor(std::vector<float>(stdev.begin(), stdev.end())).view({1, -1, 1, 1});
  const auto normalised = torch::where(out.occupied, (raw - m) / s, torch::zeros_like(raw));
  out.input = resizeImage(normalised, ih, iw, false);
  out.range = resizeImage(range, ih, iw, true);
  return out;
}

torch::Tensor labelImage(const std::vector<int64_t>& values, int64_t h, int64_t w, int64_t ih,
                         int64_t iw) {
  auto t = torch::tensor(values, torch::kLong).view({1, 1, h, w});
  if (h != ih || w != iw) {
    t = resizeImage(t.to(torch::kFloat), ih, iw, true).round().to(torch::kLong);
  }
  return t.view({ih, iw});
}

}  // namespace lps::inference

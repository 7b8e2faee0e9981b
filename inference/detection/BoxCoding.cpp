#include "inference/detection/BoxCoding.h"

#include <torch/torch.h>

namespace lps::inference {

namespace {

torch::Tensor tensorOf(const std::array<double, 4>& v, const torch::Tensor& like) {
  return torch::tensor(std::vector<double>(v.begin(), v.end()), like.options()).view({1, 4});
}

}  // namespace

torch::Tensor BoxCoder::encode(const torch::Tensor& reference, const torch::Tensor& target) const {
  torch::Tensor pw = reference.select(1, 2) - reference.select(1, 0);
  torch::Tensor ph = reference.select(1, 3) - reference.select(1, 1);
  torch::Tensor px = reference.select(1, 0) + 0.5 * pw;
  torch::Tensor py = reference.select(1, 1) + 0.5 * ph;
  torch::Tensor gw = target.select(1, 2) - target.select(1, 0);
  torch::Tensor gh = target.select(1, 3) - target.select(1, 1);
  torch::Tensor gx = target.select(1, 0) + 0.5 * gw;
  torch::Tensor gy = target.select(1, 1) + 0.5 * gh;
  torch::Tensor d =
      torch::stack({(gx - px) / pw, (gy - py) / ph, torch::log(gw / pw), torch::log(gh / ph)}, 1);
  return (d - tensorOf(means, d)) / tensorOf(stds, d);
}

torch::Tensor BoxCoder::decode(const torch::Tensor& reference, const torch::Tensor& deltas) const {
  torch::Tensor d = deltas * tensorOf(stds, deltas) + tensorOf(means, deltas);
  torch::Tensor pw = reference.select(1, 2) - reference.select(1, 0);
  torch::Tensor ph = reference.select(1, 3) - reference.select(1, 1);
  torch::Tensor px = reference.select(1, 0) + 0.5 * pw;
  torch::Tensor py = reference.select(1, 1) + 0.5 * ph;
  torch::Tensor dw = d.select(1, 2).clamp(-max_log_scale, max_log_scale);
  torch::Tensor dh = d.select(1, 3).clamp(-max_log_scale, max_log_scale);
  torch::Tensor gx = px + pw * d.select(1, 0);
  torch::Tensor gy = py + ph * d.select(1, 1);
  torch::Tensor gw = pw * torch::exp(dw);
  torch::Tensor gh = ph * torch::exp(dh);
  return torch::stack({gx - 0.5 * gw, gy - 0.5 * gh, gx + 0.5 * gw, gy + 0.5 * gh}, 1);
}

torch::Tensor clipBoxes(const torch::Tensor& boxes, int64_t height, int64_t width) {
  return torch::stack({boxes.select(1, 0).clamp(0, width), boxes.select(1, 1).clamp(0, height),
                       boxes.select(1, 2).clamp(0, width), boxes.select(1, 3).clamp(0, height)},
                      1);
}

torch::Tensor boxArea(const torch::Tensor& boxes) {
  return (boxes.select(1, 2) - boxes.select(1, 0)).clamp_min(0) *
         (boxes.select(1, 3) - boxes.select(1, 1)).clamp_min(0);
}

torch::Tensor boxIou(const torch::Tensor& a, const torch::Tensor& b) {
  torch::Tensor lt = torch::max(a.unsqueeze(1).slice(2, 0, 2), b.unsqueeze(0).slice(2, 0, 2));
  torch::Tensor rb = torch::min(a.unsqueeze(1).slice(2, 2, 4), b.unsqueeze(0).slice(2, 2, 4));
  torch::Tensor wh = (rb - lt).clamp_min(0);
  torch::Tensor inter = wh.select(2, 0) * wh.select(2, 1);
  torch::Tensor uni = boxArea(a).unsqueeze(1) + boxArea(b).unsqueeze(0) - inter;
  return inter / uni.clamp_min(1e-9);
}

}  // namespace lps::inference

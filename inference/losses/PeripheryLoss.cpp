#include "inference/losses/PeripheryLoss.h"

#include <torch/torch.h>

#include <vector>

namespace lps::inference {
namespace {

// x shifted so that out[.., y, x] = in[.., y + dy, x + dx]; `fill` outside the image.
torch::Tensor shifted(const torch::Tensor& in, int dy, int dx, double fill) {
  const int64_t H = in.size(-2), W = in.size(-1);
  auto out = torch::full_like(in, fill);
  const int64_t y0 = std::max<int64_t>(0, -dy), y1 = std::min<int64_t>(H, H - dy);
  const int64_t x0 = std::max<int64_t>(0, -dx), x1 = std::min<int64_t>(W, W - dx);
  if (y1 <= y0 || x1 <= x0) return out;
  using torch::indexing::Slice;
  out.index_put_({"...", Slice(y0, y1), Slice(x0, x1)},
                 in.index({"...", Slice(y0 + dy, y1 + dy), Slice(x0 + dx, x1 + dx)}));
  return out;
}

}  // namespace

torch::Tensor peripheryLoss(const torch::Tensor& instance_probabilities,
                            const torch::Tensor& gt_instances, const torch::Tensor& range,
                            const PeripheryLossOptions& options) {
  if (instance_probabilities.size(0) == 0) return instance_probabilities.sum() * 0.0;
  const auto p = instance_probabilities;
  const auto inside = gt_instances.to(torch::kBool);
  const auto r = range.to(p.scalar_type()) * options.range_scale;
  const auto has_point = range.gt(0);
  const int offsets[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  std::vector<torch::Tensor> terms;  // per neighbour: I x H x W weighted squared range step
  auto border = torch::zeros_like(inside);
  for (const auto& o : offsets) {
    const auto n_inside = shifted(inside, o[0], o[1], 0.0).to(torch::kBool);
    const auto n_point = shifted(has_point, o[0], o[1], 0.0).to(torch::kBool);
    const auto n_p = shifted(p, o[0], o[1], 0.0);
    const auto n_r = shifted(r, o[0], o[1], 0.0);
    // (b, n) pairs: b inside instance i (with a point), n outside it and with a point.
    const auto pair = inside & n_inside.logical_not() & n_point & has_point.unsqueeze(0);
    border = border | (inside & n_inside.logical_not());
    const auto step = (r - n_r).pow(2).unsqueeze(0);
    terms.push_back(torch::where(pair, p * (1.0 - n_p) * step, torch::zeros_like(p)));
  }
  const auto best = std::get<0>(torch::stack(terms).max(0));  // max over the 4 neighbours
  const auto border_count = border.sum();
  if (border_count.item<int64_t>() == 0) return p.sum() * 0.0;
  return -best.sum() / border_count.to(p.scalar_type());
}

}  // namespace lps::inference

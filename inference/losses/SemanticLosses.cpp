#include "inference/losses/SemanticLosses.h"

#include <torch/torch.h>

#include <algorithm>
#include <numeric>

namespace lps::inference {

torch::Tensor weightedLogLoss(const torch::Tensor& logits, const torch::Tensor& target,
                              const torch::Tensor& class_weights,
                              const WeightedLogLossOptions& options) {
  const auto log_p = torch::log_softmax(logits, 1);
  const auto valid = target.ne(options.ignore_index);
  const auto safe_target = torch::where(valid, target, torch::zeros_like(target));
  auto nll = -log_p.gather(1, safe_target.unsqueeze(1)).squeeze(1);  // B x H x W
  if (class_weights.defined()) nll = nll * class_weights.to(nll.device()).index({safe_target});
  auto per_pixel = nll.masked_select(valid);
  if (per_pixel.numel() == 0) return logits.sum() * 0.0;
  if (options.ohem_fraction < 1.0) {
    const int64_t keep =
        std::max<int64_t>(1, static_cast<int64_t>(per_pixel.numel() * options.ohem_fraction));
    per_pixel = std::get<0>(per_pixel.topk(keep));
  }
  return per_pixel.mean();
}

torch::Tensor lovaszGradient(const torch::Tensor& sorted_foreground) {
  const auto gts = sorted_foreground.sum();
  const auto intersection = gts - sorted_foreground.cumsum(0);
  const auto union_ = gts + (1.0 - sorted_foreground).cumsum(0);
  auto jaccard = 1.0 - intersection / union_;
  const int64_t n = sorted_foreground.numel();
  if (n > 1) {
    jaccard =
        torch::cat({jaccard.slice(0, 0, 1), jaccard.slice(0, 1, n) - jaccard.slice(0, 0, n - 1)});
  }
  return jaccard;
}

torch::Tensor lovaszSoftmax(const torch::Tensor& probabilities, const torch::Tensor& target,
                            int64_t ignore_index) {
  const int64_t classes = probabilities.size(1);
  // Flatten to P x C with the ignored pixels removed.
  const auto flat_p = probabilities.permute({0, 2, 3, 1}).reshape({-1, classes});
  const auto flat_t = target.reshape({-1});
  const auto keep = flat_t.ne(ignore_index).nonzero().squeeze(1);
  const auto p = flat_p.index_select(0, keep);
  const auto t = flat_t.index_select(0, keep);
  std::vector<torch::Tensor> losses;
  for (int64_t c = 0; c < classes; ++c) {
    if (c == ignore_index) continue;
    const auto fg = t.eq(c).to(p.scalar_type());
    if (fg.sum().item<double>() == 0.0) continue;  // "present" classes only, as the paper's code
    const auto errors = (fg - p.select(1, c)).abs();
    const auto sorted = errors.sort(0, /*descending=*/true);
    const auto& errors_sorted = std::get<0>(sorted);
    const auto fg_sorted = fg.index_select(0, std::get<1>(sorted));
    losses.push_back(torch::dot(errors_sorted, lovaszGradient(fg_sorted)));
  }
  if (losses.empty()) return probabilities.sum() * 0.0;
  return torch::stack(losses).mean();
}

std::vector<float> classWeightsFromFrequencies(const std::vector<double>& counts,
                                               int64_t ignore_index, double epsilon) {
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  std::vector<float> weights(counts.size(), 0.f);
  for (std::size_t c = 0; c < counts.size(); ++c) {
    if (static_cast<int64_t>(c) == ignore_index) continue;
    const double f = total > 0 ? counts[c] / total : 0.0;
    weights[c] = static_cast<float>(1.0 / (f + epsilon));
  }
  return weights;
}

}  // namespace lps::inference

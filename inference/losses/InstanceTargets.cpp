#include "inference/losses/InstanceTargets.h"

#include <torch/torch.h>

#include <map>

#include "inference/detection/BoxCoding.h"

namespace lps::inference {

GroundTruthInstances instancesFromPanoptic(const torch::Tensor& semantic,
                                           const torch::Tensor& instance,
                                           const std::vector<int>& thing_classes,
                                           int64_t min_pixels) {
  const int64_t H = semantic.size(0), W = semantic.size(1);
  const auto sem = semantic.to(torch::kLong).contiguous();
  const auto ins = instance.to(torch::kLong).contiguous();
  std::map<int, int> thing_index;
  for (std::size_t t = 0; t < thing_classes.size(); ++t) thing_index[thing_classes[t]] = t;
  struct Extent {
    int64_t x1, y1, x2, y2, pixels;
  };
  std::map<std::pair<int64_t, int64_t>, Extent> found;  // ordered: deterministic instance order
  const int64_t* s = sem.data_ptr<int64_t>();
  const int64_t* id = ins.data_ptr<int64_t>();
  for (int64_t y = 0; y < H; ++y) {
    for (int64_t x = 0; x < W; ++x) {
      const int64_t p = y * W + x;
      if (id[p] == 0 || !thing_index.count(static_cast<int>(s[p]))) continue;
      auto [it, fresh] = found.try_emplace({s[p], id[p]}, Extent{x, y, x, y, 0});
      Extent& e = it->second;
      if (!fresh) {
        e.x1 = std::min(e.x1, x);
        e.y1 = std::min(e.y1, y);
        e.x2 = std::max(e.x2, x);
        e.y2 = std::max(e.y2, y);
      }
      ++e.pixels;
    }
  }
  std::vector<float> boxes;
  std::vector<int64_t> things;
  std::vector<torch::Tensor> masks;
  for (const auto& [key, e] : found) {
    if (e.pixels < min_pixels) continue;
    boxes.insert(boxes.end(), {static_cast<float>(e.x1), static_cast<float>(e.y1),
                               static_cast<float>(e.x2 + 1), static_cast<float>(e.y2 + 1)});
    things.push_back(thing_index[static_cast<int>(key.first)]);
    masks.push_back((sem.eq(key.first) & ins.eq(key.second)).to(torch::kFloat));
  }
  GroundTruthInstances gt;
  const int64_t G = static_cast<int64_t>(things.size());
  gt.boxes = torch::tensor(boxes, torch::kFloat).reshape({G, 4});
  gt.things = torch::tensor(things, torch::kLong);
  gt.masks = G ? torch::stack(masks) : torch::zeros({0, H, W});
  return gt;
}

torch::Tensor ignoredShare(const torch::Tensor& boxes, const torch::Tensor& ignore) {
  const int64_t H = ignore.size(0), W = ignore.size(1);
  // Summed-area table with a zero first row and column: the count in [r0, r1) x [c0, c1) is
  // S[r1][c1] - S[r0][c1] - S[r1][c0] + S[r0][c0].
  auto S = torch::zeros({H + 1, W + 1}, torch::kDouble);
  S.slice(0, 1).slice(1, 1).copy_(ignore.to(torch::kDouble).cumsum(0).cumsum(1));
  const auto b = boxes.to(torch::kDouble);
  const auto c0 = b.select(1, 0).floor().clamp(0, W).to(torch::kLong);
  const auto r0 = b.select(1, 1).floor().clamp(0, H).to(torch::kLong);
  const auto c1 = b.select(1, 2).ceil().clamp(0, W).to(torch::kLong);
  const auto r1 = b.select(1, 3).ceil().clamp(0, H).to(torch::kLong);
  const auto flat = S.view({-1});
  auto at = [&](const torch::Tensor& r, const torch::Tensor& c) {
    return flat.index_select(0, r * (W + 1) + c);
  };
  const auto count = at(r1, c1) - at(r0, c1) - at(r1, c0) + at(r0, c0);
  const auto area = ((r1 - r0).clamp_min(0) * (c1 - c0).clamp_min(0)).to(torch::kDouble);
  return torch::where(area > 0, count / area.clamp_min(1), torch::zeros_like(count));
}

torch::Tensor ignoreNegativesOver(const torch::Tensor& labels, const torch::Tensor& boxes,
                                  const torch::Tensor& ignore, double max_share) {
  if (!ignore.defined() || labels.numel() == 0) return labels;
  const auto over = ignoredShare(boxes, ignore.to(boxes.device())).gt(max_share);
  return torch::where(labels.eq(0) & over, torch::full_like(labels, -1), labels);
}

IouAssignment assignByIou(const torch::Tensor& boxes, const torch::Tensor& gt_boxes,
                          const IouAssignerOptions& o) {
  const int64_t N = boxes.size(0);
  IouAssignment a;
  a.labels = torch::zeros({N}, torch::kLong);  // everything is background without GT
  a.matched = torch::zeros({N}, torch::kLong);
  if (gt_boxes.size(0) == 0 || N == 0) return a;
  const auto iou = boxIou(boxes, gt_boxes);  // N x G
  const auto best = iou.max(1);
  const auto& best_iou = std::get<0>(best);
  a.matched = std::get<1>(best);
  a.labels.fill_(-1);
  a.labels.masked_fill_(best_iou.lt(o.negative_iou), 0);
  a.labels.masked_fill_(best_iou.ge(o.positive_iou), 1);
  if (o.low_quality_min_iou > 0) {
    // Every box that ties a GT's highest IoU becomes positive for that GT.
    const auto gt_best = std::get<0>(iou.max(0));  // G
    const auto ties = iou.eq(gt_best.unsqueeze(0)) & gt_best.ge(o.low_quality_min_iou).unsqueeze(0);
    const auto any = ties.any(1);
    const auto tie_gt = ties.to(torch::kLong).argmax(1);
    a.matched = torch::where(any & a.labels.ne(1), tie_gt, a.matched);
    a.labels.masked_fill_(any, 1);
  }
  return a;
}

torch::Tensor sampleBalanced(const torch::Tensor& labels, int64_t count, double positive_fraction) {
  auto out = torch::full_like(labels, -1);
  const auto pos = labels.eq(1).nonzero().squeeze(1);
  const auto neg = labels.eq(0).nonzero().squeeze(1);
  const int64_t n_pos =
      std::min<int64_t>(pos.numel(), static_cast<int64_t>(count * positive_fraction));
  const int64_t n_neg = std::min<int64_t>(neg.numel(), count - n_pos);
  const auto chosen_pos =
      pos.index_select(0, torch::randperm(pos.numel(), torch::kLong).slice(0, 0, n_pos));
  const auto chosen_neg =
      neg.index_select(0, torch::randperm(neg.numel(), torch::kLong).slice(0, 0, n_neg));
  out.index_fill_(0, chosen_pos, 1);
  out.index_fill_(0, chosen_neg, 0);
  return out;
}

}  // namespace lps::inference

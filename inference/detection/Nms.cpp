#include "inference/detection/Nms.h"

#include <torch/torch.h>

#include <algorithm>
#include <vector>

namespace lps::inference {

torch::Tensor nms(const torch::Tensor& boxes, const torch::Tensor& scores, double iou_threshold) {
  const int64_t n = boxes.size(0);
  if (n == 0) return torch::empty({0}, torch::kLong);
  torch::Tensor order = std::get<1>(scores.sort(0, /*descending=*/true));
  torch::Tensor sorted = boxes.index_select(0, order).to(torch::kFloat).contiguous();
  const float* b = sorted.data_ptr<float>();
  std::vector<float> area(n);
  for (int64_t i = 0; i < n; ++i) {
    area[i] = std::max(0.f, b[4 * i + 2] - b[4 * i]) * std::max(0.f, b[4 * i + 3] - b[4 * i + 1]);
  }
  // IoU computed on demand: a full N x N matrix costs gigabytes for the box head's candidates.
  auto o = order.accessor<int64_t, 1>();
  std::vector<char> removed(n, 0);
  std::vector<int64_t> keep;
  for (int64_t i = 0; i < n; ++i) {
    if (removed[i]) continue;
    keep.push_back(o[i]);
    const float* bi = b + 4 * i;
    for (int64_t j = i + 1; j < n; ++j) {
      if (removed[j]) continue;
      const float* bj = b + 4 * j;
      const float w = std::min(bi[2], bj[2]) - std::max(bi[0], bj[0]);
      const float h = std::min(bi[3], bj[3]) - std::max(bi[1], bj[1]);
      if (w <= 0 || h <= 0) continue;
      const float inter = w * h;
      const float uni = area[i] + area[j] - inter;
      if (uni > 0 && inter / uni > iou_threshold) removed[j] = 1;
    }
  }
  return torch::tensor(keep, torch::kLong);
}

torch::Tensor batchedNms(const torch::Tensor& boxes, const torch::Tensor& scores,
                         const torch::Tensor& classes, double iou_threshold) {
  if (boxes.size(0) == 0) return torch::empty({0}, torch::kLong);
  // Moving each class to its own far-apart region makes cross-class IoU zero.
  torch::Tensor offset = classes.to(boxes.scalar_type()) * (boxes.max() - boxes.min() + 1);
  return nms(boxes + offset.unsqueeze(1), scores, iou_threshold);
}

}  // namespace lps::inference

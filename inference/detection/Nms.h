#pragma once
// Greedy non-maximum suppression (no torchvision in Debian's LibTorch).

#include <torch/types.h>

namespace lps::inference {

// Indices (int64) of the kept boxes, by descending score: a box is dropped when its IoU with an
// already kept, higher-scoring box exceeds `iou_threshold`.
torch::Tensor nms(const torch::Tensor& boxes, const torch::Tensor& scores, double iou_threshold);

// Suppression only among boxes of the same class.
torch::Tensor batchedNms(const torch::Tensor& boxes, const torch::Tensor& scores,
                         const torch::Tensor& classes, double iou_threshold);

}  // namespace lps::inference

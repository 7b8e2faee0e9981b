#pragma once
// Ground truth for the instance head, and Mask R-CNN's target assignment and sampling
// (REFERENCE.md section 4): IoU assignment of anchors (0.7 / 0.3) and RoIs (0.5), balanced
// sampling of 256 anchors at 50% positives and 256 RoIs at 25% positives.

#include <torch/types.h>

#include <vector>

#include "model/core/ChainedSetter.h"

namespace lps::inference {

// Instances of one image, from its projected panoptic labels.
struct GroundTruthInstances {
  torch::Tensor boxes;   // G x 4 float: x1, y1, x2, y2 in input pixels (pixel edges)
  torch::Tensor things;  // G int64: index into the thing classes
  torch::Tensor masks;   // G x H x W float 0/1
  // H x W bool: occupied pixels left unlabelled (by a pseudo-label generator); undefined = none.
  torch::Tensor ignore;
  int64_t size() const { return boxes.defined() ? boxes.size(0) : 0; }
};

// semantic: H x W int64 learning ids; instance: H x W int64 ids (0 = none). Each distinct
// (thing class, instance id > 0) pair with at least `min_pixels` pixels becomes one instance.
GroundTruthInstances instancesFromPanoptic(const torch::Tensor& semantic,
                                           const torch::Tensor& instance,
                                           const std::vector<int>& thing_classes,
                                           int64_t min_pixels = 1);

struct IouAssignerOptions {
  double positive_iou = 0.7;
  double negative_iou = 0.3;
  // Also make each GT's best anchor positive when its IoU is at least this (Faster R-CNN), so
  // that small objects get anchors; <= 0 disables.
  double low_quality_min_iou = 0.3;
  LPS_SETTER(positiveIou, positive_iou)
  LPS_SETTER(negativeIou, negative_iou)
  LPS_SETTER(lowQualityMinIou, low_quality_min_iou)
};

struct IouAssignment {
  torch::Tensor labels;   // N int64: 1 positive, 0 negative, -1 ignored
  torch::Tensor matched;  // N int64: index of the best GT (meaningful for positives)
};

IouAssignment assignByIou(const torch::Tensor& boxes, const torch::Tensor& gt_boxes,
                          const IouAssignerOptions& options);

// Share of the pixels each box (N x 4, pixel edges) touches that are ignored: columns
// floor(x1) .. ceil(x2) - 1 and rows likewise, clipped to the image; 0 for an empty clip.
torch::Tensor ignoredShare(const torch::Tensor& boxes, const torch::Tensor& ignore);

// Negatives (0) whose boxes lie over ignored pixels by more than `max_share` become -1: an
// unlabelled region may hold an object the generator dropped, so it must not teach "background".
// No-op when `ignore` is undefined.
torch::Tensor ignoreNegativesOver(const torch::Tensor& labels, const torch::Tensor& boxes,
                                  const torch::Tensor& ignore, double max_share = 0.5);

// Keeps at most `count` labelled entries, positives up to count * positive_fraction and the
// rest negatives, chosen at random (torch's global generator); the others become -1.
torch::Tensor sampleBalanced(const torch::Tensor& labels, int64_t count, double positive_fraction);

}  // namespace lps::inference

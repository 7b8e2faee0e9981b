#pragma once
// Mask R-CNN losses of the instance head (REFERENCE.md section 4): RPN objectness (BCE) and box
// (smooth L1) on 256 sampled anchors; RoI classification (CE), box (smooth L1) and mask
// (per-pixel BCE on the GT class's 28 x 28 mask) on 256 sampled RoIs, GT boxes added as
// proposals. Equal weights, as the paper. Boxes mostly over pixels left unlabelled
// (GroundTruthInstances::ignore) are not sampled as negatives.

#include <torch/types.h>

#include <vector>

#include "inference/detection/InstanceHead.h"
#include "inference/losses/InstanceTargets.h"

namespace lps::inference {

struct InstanceLossOptions {
  IouAssignerOptions rpn_assigner{};  // 0.7 / 0.3
  int64_t rpn_samples = 256;
  double rpn_positive_fraction = 0.5;
  int64_t train_proposals = 2000;  // per level and in total, NMS 0.7
  double proposal_nms_iou = 0.7;
  IouAssignerOptions roi_assigner =
      IouAssignerOptions().positiveIou(0.5).negativeIou(0.5).lowQualityMinIou(0.0);
  int64_t roi_samples = 256;
  double roi_positive_fraction = 0.25;
  int64_t mask_size = 28;
  double rpn_smooth_l1_beta = 1.0 / 9.0;
  double roi_smooth_l1_beta = 1.0;
  // Anchors and RoIs over more than this share of ignored pixels are never negatives.
  double max_ignored_share = 0.5;
};

struct InstanceLosses {
  torch::Tensor rpn_objectness, rpn_box, roi_class, roi_box, mask;
  torch::Tensor total() const { return rpn_objectness + rpn_box + roi_class + roi_box + mask; }
};

// pyramid: per level B x C x h x w; gt: one entry per image of the batch.
InstanceLosses instanceHeadLosses(InstanceHeadImpl& head, const std::vector<torch::Tensor>& pyramid,
                                  const std::vector<GroundTruthInstances>& gt, int64_t image_height,
                                  int64_t image_width, const InstanceLossOptions& options = {});

}  // namespace lps::inference

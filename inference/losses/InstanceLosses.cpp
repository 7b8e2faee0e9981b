#include "inference/losses/InstanceLosses.h"

#include <torch/torch.h>

#include "inference/detection/RoiAlign.h"

namespace lps::inference {
namespace {

namespace F = torch::nn::functional;

torch::Tensor smoothL1Sum(const torch::Tensor& a, const torch::Tensor& b, double beta) {
  return F::smooth_l1_loss(a, b, F::SmoothL1LossFuncOptions().reduction(torch::kSum).beta(beta));
}

torch::Tensor withBatchColumn(const torch::Tensor& boxes, int64_t index) {
  return torch::cat(
      {torch::full({boxes.size(0), 1}, static_cast<double>(index), boxes.options()), boxes}, 1);
}

}  // namespace

InstanceLosses instanceHeadLosses(InstanceHeadImpl& head, const std::vector<torch::Tensor>& pyramid,
                                  const std::vector<GroundTruthInstances>& gt, int64_t image_height,
                                  int64_t image_width, const InstanceLossOptions& o) {
  const int64_t batch = static_cast<int64_t>(gt.size());
  const RpnOutput rpn = head.rpn->forward(pyramid);
  const auto anchors = torch::cat(rpn.anchors, 0);
  const auto objectness = torch::cat(rpn.objectness, 1);  // B x N
  const auto deltas = torch::cat(rpn.deltas, 1);          // B x N x 4

  InstanceLosses losses;
  const auto zero = objectness.sum() * 0.0;
  losses.rpn_objectness = zero;
  losses.rpn_box = zero;
  std::vector<torch::Tensor> rois, roi_things, roi_targets, roi_labels, roi_gt_index;
  ProposalOptions proposal_options;
  proposal_options.per_level = o.train_proposals;
  proposal_options.total = o.train_proposals;
  proposal_options.nms_iou = o.proposal_nms_iou;
  std::vector<std::pair<torch::Tensor, torch::Tensor>> proposals;
  {
    torch::NoGradGuard no_grad;  // proposals are inputs of the second stage, not a path back
    proposals = head.rpn->proposals(rpn, image_height, image_width, proposal_options);
  }
  for (int64_t b = 0; b < batch; ++b) {
    const auto& g = gt[b];
    const auto gt_boxes = g.boxes.to(anchors.options());
    // Stage one: anchors.
    const auto assigned = assignByIou(anchors, gt_boxes, o.rpn_assigner);
    const auto sampled =
        sampleBalanced(ignoreNegativesOver(assigned.labels, anchors, g.ignore, o.max_ignored_share),
                       o.rpn_samples, o.rpn_positive_fraction);
    const auto used = sampled.ge(0).nonzero().squeeze(1);
    const auto positive = sampled.eq(1).nonzero().squeeze(1);
    const double norm = std::max<int64_t>(1, used.numel());
    losses.rpn_objectness =
        losses.rpn_objectness +
        F::binary_cross_entropy_with_logits(
            objectness[b].index_select(0, used),
            sampled.index_select(0, used).to(objectness.dtype()),
            F::BinaryCrossEntropyWithLogitsFuncOptions().reduction(torch::kSum)) /
            norm / batch;
    if (positive.numel() > 0) {
      const auto targets = head.rpn->coder.encode(
          anchors.index_select(0, positive),
          gt_boxes.index_select(0, assigned.matched.index_select(0, positive)));
      losses.rpn_box = losses.rpn_box + smoothL1Sum(deltas[b].index_select(0, positive), targets,
                                                    o.rpn_smooth_l1_beta) /
                                            norm / batch;
    }
    // Stage two: proposals plus the GT boxes themselves.
    const auto candidates = torch::cat({proposals[b].first.to(anchors.options()), gt_boxes}, 0);
    const auto roi_assigned = assignByIou(candidates, gt_boxes, o.roi_assigner);
    const auto roi_sampled = sampleBalanced(
        ignoreNegativesOver(roi_assigned.labels, candidates, g.ignore, o.max_ignored_share),
        o.roi_samples, o.roi_positive_fraction);
    const auto keep = roi_sampled.ge(0).nonzero().squeeze(1);
    const auto boxes = candidates.index_select(0, keep);
    const auto labels = roi_sampled.index_select(0, keep);
    const auto matched = roi_assigned.matched.index_select(0, keep);
    rois.push_back(withBatchColumn(boxes, b));
    roi_labels.push_back(labels);
    roi_gt_index.push_back(matched);
    const auto things = gt_boxes.size(0) ? g.things.index_select(0, matched)
                                         : torch::zeros({boxes.size(0)}, torch::kLong);
    roi_things.push_back(things);
    roi_targets.push_back(gt_boxes.size(0)
                              ? head.box_coder.encode(boxes, gt_boxes.index_select(0, matched))
                              : torch::zeros_like(boxes));
  }
  const auto all_rois = torch::cat(rois, 0);
  const auto labels = torch::cat(roi_labels, 0);
  const auto things = torch::cat(roi_things, 0);
  const auto box_targets = torch::cat(roi_targets, 0);
  const auto& strides = head.options.anchors().strides;
  const auto box_features =
      multiLevelRoiAlign(pyramid, strides, all_rois, head.options.box_roi_size(),
                         head.options.sampling_ratio(), head.options.canonical_size());
  const BoxHeadOutput box_out = head.box_head->forward(box_features);
  const auto class_target = torch::where(labels.eq(1), things + 1, torch::zeros_like(things));
  losses.roi_class = F::cross_entropy(box_out.class_logits, class_target);
  const auto positive = labels.eq(1).nonzero().squeeze(1);
  if (positive.numel() == 0) {
    losses.roi_box = box_out.deltas.sum() * 0.0;
    losses.mask = zero;
    return losses;
  }
  const auto pos_things = things.index_select(0, positive);
  const auto pos_deltas = box_out.deltas.index_select(0, positive)
                              .gather(1, pos_things.view({-1, 1, 1}).expand({-1, 1, 4}))
                              .squeeze(1);
  losses.roi_box =
      smoothL1Sum(pos_deltas, box_targets.index_select(0, positive), o.roi_smooth_l1_beta) /
      std::max<int64_t>(1, labels.numel());
  // Masks: the GT mask of each positive RoI, RoIAligned to 28 x 28 and thresholded.
  const auto pos_rois = all_rois.index_select(0, positive);
  const auto mask_features =
      multiLevelRoiAlign(pyramid, strides, pos_rois, head.options.mask_roi_size(),
                         head.options.sampling_ratio(), head.options.canonical_size());
  const auto mask_logits = head.mask_head->forward(mask_features);  // P x T x 28 x 28
  const auto chosen = mask_logits.gather(
      1, pos_things.view({-1, 1, 1, 1}).expand({-1, 1, mask_logits.size(2), mask_logits.size(3)}));
  std::vector<torch::Tensor> targets;
  const auto gt_index = torch::cat(roi_gt_index, 0).index_select(0, positive);
  const auto roi_batch = pos_rois.select(1, 0).to(torch::kLong);
  for (int64_t i = 0; i < positive.numel(); ++i) {
    const int64_t b = roi_batch[i].item<int64_t>();
    const auto mask = gt[b].masks.index({gt_index[i].item<int64_t>()}).to(mask_logits.dtype());
    auto roi = pos_rois[i].clone();
    roi[0] = 0;
    targets.push_back(roiAlign(mask.view({1, 1, mask.size(0), mask.size(1)}), roi.view({1, 5}),
                               RoiAlignOptions().setOutputSize(o.mask_size).setSamplingRatio(2)));
  }
  const auto mask_target = torch::cat(targets, 0).ge(0.5).to(mask_logits.dtype());
  losses.mask = F::binary_cross_entropy_with_logits(chosen, mask_target);
  return losses;
}

}  // namespace lps::inference

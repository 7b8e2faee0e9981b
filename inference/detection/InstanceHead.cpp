#include "inference/detection/InstanceHead.h"

#include <torch/torch.h>

#include <algorithm>

#include "inference/detection/Nms.h"
#include "inference/detection/RoiAlign.h"

namespace lps::inference {

InstanceHeadImpl::InstanceHeadImpl(const InstanceHeadOptions& o) : options(o) {
  box_coder.setStds({0.1, 0.1, 0.2, 0.2});
  rpn = register_module("rpn", RegionProposalNetwork(o.channels(), o.anchors()));
  box_head = register_module("box_head", BoxHead(BoxHeadOptions(o.channels(), o.num_things())
                                                     .roi_size(o.box_roi_size())
                                                     .hidden(o.box_hidden())));
  mask_head = register_module("mask_head", MaskHead(MaskHeadOptions(o.channels(), o.num_things())
                                                        .channels(o.mask_channels())
                                                        .convs(o.mask_convs())));
}

std::vector<Detections> InstanceHeadImpl::detect(const std::vector<torch::Tensor>& pyramid,
                                                 int64_t image_height, int64_t image_width,
                                                 const ControlParameters& controls) {
  const std::vector<int>& strides = options.anchors().strides;
  ProposalOptions proposal_options;
  proposal_options.per_level = controls.rpn_proposals;
  proposal_options.total = controls.rpn_proposals;
  proposal_options.nms_iou = controls.rpn_nms_iou;
  const RpnOutput rpn_out = rpn(pyramid);
  const auto proposals = rpn->proposals(rpn_out, image_height, image_width, proposal_options);
  const int64_t things = options.num_things();

  std::vector<Detections> result;
  for (size_t b = 0; b < proposals.size(); ++b) {
    const torch::Tensor& boxes = proposals[b].first;
    const int64_t r = boxes.size(0);
    auto batch_column = [&](const torch::Tensor& bx) {
      return torch::cat({torch::full({bx.size(0), 1}, static_cast<double>(b), bx.options()), bx},
                        1);
    };
    torch::Tensor features =
        multiLevelRoiAlign(pyramid, strides, batch_column(boxes), options.box_roi_size(),
                           options.sampling_ratio(), options.canonical_size());
    const BoxHeadOutput head = box_head(features);
    torch::Tensor probs = torch::softmax(head.class_logits, 1).slice(1, 1);  // R x T
    torch::Tensor repeated = boxes.repeat_interleave(things, 0);             // (R T) x 4
    torch::Tensor decoded = box_coder.decode(repeated, head.deltas.reshape({-1, 4}));
    decoded = clipBoxes(decoded, image_height, image_width);
    torch::Tensor scores = probs.reshape({-1});
    torch::Tensor classes = torch::arange(things, torch::kLong).repeat({r});
    // Detections the panoptic fusion would drop (score <= c_t) get no mask: the mask head is
    // the most expensive part of the instance head on a CPU.
    const double min_score = std::max(controls.rcnn_score_threshold, controls.confidence_threshold);
    torch::Tensor candidate =
        torch::nonzero((scores > min_score) & (boxArea(decoded) > 1e-3)).view({-1});
    decoded = decoded.index_select(0, candidate);
    scores = scores.index_select(0, candidate);
    classes = classes.index_select(0, candidate);
    torch::Tensor keep = batchedNms(decoded, scores, classes, controls.rcnn_nms_iou)
                             .slice(0, 0, controls.max_detections);
    Detections d;
    d.boxes = decoded.index_select(0, keep);
    d.scores = scores.index_select(0, keep);
    d.things = classes.index_select(0, keep);
    const int64_t n = d.boxes.size(0);
    if (n > 0) {
      torch::Tensor mask_features =
          multiLevelRoiAlign(pyramid, strides, batch_column(d.boxes), options.mask_roi_size(),
                             options.sampling_ratio(), options.canonical_size());
      torch::Tensor all_masks = mask_head(mask_features);  // D x T x 28 x 28
      d.masks =
          all_masks
              .gather(
                  1,
                  d.things.view({n, 1, 1, 1}).expand({n, 1, all_masks.size(2), all_masks.size(3)}))
              .squeeze(1);
    } else {
      d.masks = torch::zeros({0, 2 * options.mask_roi_size(), 2 * options.mask_roi_size()},
                             pyramid[0].options());
    }
    result.push_back(std::move(d));
  }
  return result;
}

}  // namespace lps::inference

#include "inference/detection/RegionProposalNetwork.h"

#include <torch/torch.h>

#include "inference/detection/Nms.h"

namespace lps::inference {

RegionProposalNetworkImpl::RegionProposalNetworkImpl(int64_t channels, AnchorOptions anchors)
    : anchor_options(std::move(anchors)) {
  const int64_t a = anchor_options.anchorsPerCell();
  conv = register_module("conv", ConvBnAct(ConvBnActOptions(channels, channels, 3)));
  objectness =
      register_module("objectness", torch::nn::Conv2d(torch::nn::Conv2dOptions(channels, a, 1)));
  deltas =
      register_module("deltas", torch::nn::Conv2d(torch::nn::Conv2dOptions(channels, 4 * a, 1)));
}

RpnOutput RegionProposalNetworkImpl::forward(const std::vector<torch::Tensor>& pyramid) {
  RpnOutput out;
  const int64_t a = anchor_options.anchorsPerCell();
  for (size_t l = 0; l < pyramid.size(); ++l) {
    const int64_t b = pyramid[l].size(0), h = pyramid[l].size(2), w = pyramid[l].size(3);
    torch::Tensor f = conv(pyramid[l]);
    // B x A x H x W -> B x (H W A), the anchor order.
    out.objectness.push_back(objectness(f).permute({0, 2, 3, 1}).reshape({b, -1}));
    out.deltas.push_back(
        deltas(f).view({b, a, 4, h, w}).permute({0, 3, 4, 1, 2}).reshape({b, -1, 4}));
    out.anchors.push_back(
        levelAnchors(anchor_options, static_cast<int>(l), h, w).to(pyramid[l].options()));
  }
  return out;
}

std::vector<std::pair<torch::Tensor, torch::Tensor>> RegionProposalNetworkImpl::proposals(
    const RpnOutput& out, int64_t image_height, int64_t image_width,
    const ProposalOptions& o) const {
  std::vector<std::pair<torch::Tensor, torch::Tensor>> result;
  const int64_t batch = out.objectness.empty() ? 0 : out.objectness[0].size(0);
  for (int64_t b = 0; b < batch; ++b) {
    std::vector<torch::Tensor> boxes, scores;
    for (size_t l = 0; l < out.objectness.size(); ++l) {
      torch::Tensor logit = out.objectness[l][b].detach();
      const int64_t k = std::min<int64_t>(o.per_level, logit.size(0));
      auto [top, index] = logit.topk(k);
      torch::Tensor box = coder.decode(out.anchors[l].index_select(0, index),
                                       out.deltas[l][b].detach().index_select(0, index));
      box = clipBoxes(box, image_height, image_width);
      torch::Tensor score = torch::sigmoid(top);
      torch::Tensor big = torch::nonzero(boxArea(box) > o.min_size).view({-1});
      box = box.index_select(0, big);
      score = score.index_select(0, big);
      torch::Tensor keep = nms(box, score, o.nms_iou).slice(0, 0, o.per_level);
      boxes.push_back(box.index_select(0, keep));
      scores.push_back(score.index_select(0, keep));
    }
    torch::Tensor all_boxes = torch::cat(boxes, 0), all_scores = torch::cat(scores, 0);
    const int64_t k = std::min<int64_t>(o.total, all_scores.size(0));
    auto [top, index] = all_scores.topk(k);
    result.emplace_back(all_boxes.index_select(0, index), top);
  }
  return result;
}

}  // namespace lps::inference

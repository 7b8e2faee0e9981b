#pragma once
// RPN of the instance head: one shared 3x3 conv (BN + LeakyReLU) and 1x1 objectness / box
// delta convs applied to every pyramid level; proposals are selected per level (top-k, decode,
// clip, NMS) and then over all levels.

#include <torch/nn.h>

#include <vector>

#include "inference/detection/AnchorGenerator.h"
#include "inference/detection/BoxCoding.h"
#include "inference/nn/ConvBnAct.h"

namespace lps::inference {

struct RpnOutput {
  std::vector<torch::Tensor> objectness;  // per level: B x (H*W*A) logits
  std::vector<torch::Tensor> deltas;      // per level: B x (H*W*A) x 4
  std::vector<torch::Tensor> anchors;     // per level: (H*W*A) x 4
};

struct ProposalOptions {
  int64_t per_level = 1000;  // kept before and after NMS per level
  int64_t total = 1000;
  double nms_iou = 0.7;
  double min_size = 1e-3;  // drop degenerate boxes
};

class RegionProposalNetworkImpl : public torch::nn::Module {
 public:
  RegionProposalNetworkImpl(int64_t channels, AnchorOptions anchors);
  RpnOutput forward(const std::vector<torch::Tensor>& pyramid);
  // Per image: P x 4 boxes and P scores (sigmoid), highest first.
  std::vector<std::pair<torch::Tensor, torch::Tensor>> proposals(const RpnOutput& out,
                                                                 int64_t image_height,
                                                                 int64_t image_width,
                                                                 const ProposalOptions& o) const;

  AnchorOptions anchor_options;
  BoxCoder coder;
  ConvBnAct conv{nullptr};
  torch::nn::Conv2d objectness{nullptr};
  torch::nn::Conv2d deltas{nullptr};
};
TORCH_MODULE(RegionProposalNetwork);

}  // namespace lps::inference

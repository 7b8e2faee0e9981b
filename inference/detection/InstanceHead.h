#pragma once
// The instance head: Mask R-CNN over the range-aware pyramid. RPN proposals -> multi-level
// RoIAlign (7x7) -> box head -> per-class decoding, score threshold (the larger of the RCNN
// score threshold and the fusion's confidence threshold) and class-wise NMS -> RoIAlign (14x14)
// of the detections -> mask head (28x28 logits of the detected class).

#include <torch/nn.h>

#include <vector>

#include "inference/ControlParameters.h"
#include "inference/detection/BoxHead.h"
#include "inference/detection/MaskHead.h"
#include "inference/detection/RegionProposalNetwork.h"

namespace lps::inference {

struct InstanceHeadOptions {
  InstanceHeadOptions(int64_t channels, int64_t things)
      : channels_(channels), num_things_(things) {}
  TORCH_ARG(int64_t, channels);
  TORCH_ARG(int64_t, num_things);
  TORCH_ARG(AnchorOptions, anchors);
  TORCH_ARG(int64_t, box_hidden) = 1024;
  TORCH_ARG(int64_t, mask_channels) = 256;
  TORCH_ARG(int64_t, mask_convs) = 4;
  TORCH_ARG(int64_t, box_roi_size) = 7;
  TORCH_ARG(int64_t, mask_roi_size) = 14;
  TORCH_ARG(int64_t, sampling_ratio) = 2;
  TORCH_ARG(double, canonical_size) = 56.0;
};

// Detections of one image, highest score first.
struct Detections {
  torch::Tensor boxes;   // D x 4, input pixels
  torch::Tensor scores;  // D
  torch::Tensor things;  // D int64, index into the thing classes
  torch::Tensor masks;   // D x 28 x 28 logits of the detected class
};

class InstanceHeadImpl : public torch::nn::Module {
 public:
  explicit InstanceHeadImpl(const InstanceHeadOptions& options);
  std::vector<Detections> detect(const std::vector<torch::Tensor>& pyramid, int64_t image_height,
                                 int64_t image_width, const ControlParameters& controls);

  InstanceHeadOptions options;
  BoxCoder box_coder;  // stds 0.1, 0.1, 0.2, 0.2
  RegionProposalNetwork rpn{nullptr};
  BoxHead box_head{nullptr};
  MaskHead mask_head{nullptr};
};
TORCH_MODULE(InstanceHead);

}  // namespace lps::inference

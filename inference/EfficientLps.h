#pragma once
// The whole EfficientLPS network: PCM -> EfficientNet encoder -> 2-way FPN, REN in parallel on
// the range channel, range-aware fusion per scale, then the distance-dependent semantic head and
// the Mask R-CNN instance head. Panoptic fusion and back-projection follow outside the module.

#include <torch/nn.h>

#include <vector>

#include "inference/ControlParameters.h"
#include "inference/EfficientLpsConfig.h"
#include "inference/detection/InstanceHead.h"
#include "inference/nn/EfficientNetEncoder.h"
#include "inference/nn/ProximityConvolution.h"
#include "inference/nn/RangeAwareFusion.h"
#include "inference/nn/SemanticHead.h"
#include "inference/nn/TwoWayFpn.h"

namespace lps::inference {

// Shared backbone outputs, x4..x32 each.
struct BackboneFeatures {
  std::vector<torch::Tensor> encoder;  // main encoder
  std::vector<torch::Tensor> range;    // R_s: REN features, or the downsampled range channel
  std::vector<torch::Tensor> fpn;      // P_s
  std::vector<torch::Tensor> pyramid;  // RP_s
};

struct NetworkOutput {
  BackboneFeatures backbone;
  torch::Tensor semantic_logits;  // B x classes x H x W (input size)
  std::vector<Detections> detections;
};

class EfficientLpsImpl : public torch::nn::Module {
 public:
  explicit EfficientLpsImpl(const EfficientLpsConfig& config);

  // input: B x 5 x H x W normalised (range, intensity, x, y, z; empty pixels 0);
  // range: B x 1 x H x W in metres, 0 where empty (drives the proximity convolution).
  BackboneFeatures backbone(const torch::Tensor& input, const torch::Tensor& range);
  torch::Tensor semanticLogits(const BackboneFeatures& features, int64_t height, int64_t width);
  NetworkOutput forward(const torch::Tensor& input, const torch::Tensor& range,
                        const ControlParameters& controls);

  const EfficientLpsConfig& config() const { return config_; }

  ProximityConvolution pcm{nullptr};
  ConvBnAct input_conv{nullptr};  // PCM ablation: a plain 3x3 conv
  EfficientNetEncoder encoder{nullptr};
  EfficientNetEncoder range_encoder{nullptr};
  TwoWayFpn fpn{nullptr};
  torch::nn::ModuleList range_fusion{nullptr};
  SemanticHead semantic_head{nullptr};
  InstanceHead instance_head{nullptr};

 private:
  EfficientLpsConfig config_;
};
TORCH_MODULE(EfficientLps);

}  // namespace lps::inference

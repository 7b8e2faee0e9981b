#include "inference/EfficientLps.h"

namespace lps::inference {

namespace F = torch::nn::functional;

EfficientLpsImpl::EfficientLpsImpl(const EfficientLpsConfig& c) : config_(c) {
  const int64_t channels_in = 5;
  if (c.use_proximity_conv) {
    pcm = register_module("pcm",
                          ProximityConvolution(ProximityConvOptions(channels_in, c.pcm_channels)
                                                   .search_grid(c.pcm_search_grid)
                                                   .kernel(c.pcm_kernel)));
  } else {
    input_conv = register_module(
        "input_conv", ConvBnAct(ConvBnActOptions(channels_in, c.pcm_channels, c.pcm_kernel)));
  }
  encoder = register_module("encoder", EfficientNetEncoder(EfficientNetOptions(
                                           c.pcm_channels, c.encoder_width, c.encoder_depth)));
  std::array<int64_t, 4> range_channels{1, 1, 1, 1};
  if (c.use_range_encoder) {
    range_encoder = register_module(
        "range_encoder", EfficientNetEncoder(EfficientNetOptions(1, c.ren_width, c.ren_depth)));
    range_channels = range_encoder->outputChannels();
  }
  fpn = register_module("fpn",
                        TwoWayFpn(TwoWayFpnOptions(encoder->outputChannels(), c.fpn_channels)));
  range_fusion = register_module("range_fusion", torch::nn::ModuleList());
  for (int64_t rc : range_channels) {
    range_fusion->push_back(
        RangeAwareFusion(RangeAwareFusionOptions(c.fpn_channels, rc).mode(c.range_fusion)));
  }
  semantic_head = register_module(
      "semantic_head",
      SemanticHead(SemanticHeadOptions(c.fpn_channels, range_channels, c.num_classes)
                       .dpc_channels(c.dpc_channels)
                       .dpc_range_channels(c.dpc_range_channels)
                       .lsfe_channels(c.lsfe_channels)
                       .lsfe_out_channels(c.lsfe_out_channels)
                       .rlsfe_max_dilation(c.rlsfe_max_dilation)
                       .rdpc_max_dilation(c.rdpc_max_dilation)
                       .range_guided(c.range_guided_heads)));
  AnchorOptions anchors;
  anchors.setScale(c.anchor_scale).setRatios(c.anchor_ratios).setStrides(c.anchor_strides);
  instance_head = register_module(
      "instance_head", InstanceHead(InstanceHeadOptions(c.fpn_channels, c.numThingClasses())
                                        .anchors(anchors)
                                        .box_hidden(c.box_head_channels)
                                        .mask_channels(c.mask_head_channels)
                                        .mask_convs(c.mask_head_convs)
                                        .box_roi_size(c.box_roi_size)
                                        .mask_roi_size(c.mask_roi_size)
                                        .sampling_ratio(c.roi_sampling_ratio)
                                        .canonical_size(c.roi_canonical_size)));
}

BackboneFeatures EfficientLpsImpl::backbone(const torch::Tensor& input,
                                            const torch::Tensor& range) {
  BackboneFeatures f;
  torch::Tensor x = pcm ? pcm(input, range) : input_conv(input);
  f.encoder = encoder(x);
  f.fpn = fpn(f.encoder);
  torch::Tensor range_channel = input.slice(1, 0, 1);
  if (range_encoder) {
    f.range = range_encoder(range_channel);
  } else {
    for (const torch::Tensor& p : f.fpn) {
      f.range.push_back(F::adaptive_avg_pool2d(
          range_channel, F::AdaptiveAvgPool2dFuncOptions({p.size(2), p.size(3)})));
    }
  }
  for (size_t s = 0; s < 4; ++s) {
    f.range[s] = resizeLike(f.range[s], f.fpn[s]);
    f.pyramid.push_back(range_fusion[s]->as<RangeAwareFusionImpl>()->forward(f.fpn[s], f.range[s]));
  }
  return f;
}

torch::Tensor EfficientLpsImpl::semanticLogits(const BackboneFeatures& f, int64_t height,
                                               int64_t width) {
  return semantic_head(f.pyramid, f.range, height, width);
}

NetworkOutput EfficientLpsImpl::forward(const torch::Tensor& input, const torch::Tensor& range,
                                        const ControlParameters& controls) {
  NetworkOutput out;
  const int64_t h = input.size(2), w = input.size(3);
  out.backbone = backbone(input, range);
  out.semantic_logits = semanticLogits(out.backbone, h, w);
  out.detections = instance_head->detect(out.backbone.pyramid, h, w, controls);
  return out;
}

}  // namespace lps::inference

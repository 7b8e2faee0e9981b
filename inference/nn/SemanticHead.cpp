#include "inference/nn/SemanticHead.h"

#include "inference/nn/TwoWayFpn.h"

namespace lps::inference {

namespace F = torch::nn::functional;

SemanticHeadImpl::SemanticHeadImpl(const SemanticHeadOptions& o) {
  const auto& g = o.guide_channels();
  auto lsfe = [&](int64_t guide) {
    return RangeGuidedLsfe(LsfeOptions(o.in_channels(), guide)
                               .channels(o.lsfe_channels())
                               .out_channels(o.lsfe_out_channels())
                               .max_dilation(o.rlsfe_max_dilation())
                               .range_guided(o.range_guided()));
  };
  auto dpc = [&](int64_t guide) {
    return RangeGuidedDpc(DpcOptions(o.in_channels(), guide)
                              .channels(o.dpc_channels())
                              .range_channels(o.dpc_range_channels())
                              .out_channels(o.dpc_channels())
                              .max_dilation(o.rdpc_max_dilation())
                              .range_guided(o.range_guided()));
  };
  lsfe_4 = register_module("lsfe_4", lsfe(g[0]));
  lsfe_8 = register_module("lsfe_8", lsfe(g[1]));
  dpc_16 = register_module("dpc_16", dpc(g[2]));
  dpc_32 = register_module("dpc_32", dpc(g[3]));
  const int64_t d = o.dpc_channels(), l = o.lsfe_out_channels();
  // Each correction outputs the channels of the scale it is added to.
  top_down_32 = register_module("top_down_32", MismatchCorrection(d, d));
  top_down_16 = register_module("top_down_16", MismatchCorrection(d, l));
  top_down_8 = register_module("top_down_8", MismatchCorrection(l, l));
  bottom_up_4 = register_module("bottom_up_4", MismatchCorrection(l, l));
  bottom_up_8 = register_module("bottom_up_8", MismatchCorrection(l, d));
  bottom_up_16 = register_module("bottom_up_16", MismatchCorrection(d, d));
  classifier = register_module(
      "classifier", torch::nn::Conv2d(torch::nn::Conv2dOptions(2 * l + 2 * d, o.num_classes(), 1)));
}

torch::Tensor SemanticHeadImpl::forward(const std::vector<torch::Tensor>& rp,
                                        const std::vector<torch::Tensor>& guides,
                                        int64_t out_height, int64_t out_width) {
  TORCH_CHECK(rp.size() == 4 && guides.size() == 4, "semantic head expects four scales");
  torch::Tensor s4 = lsfe_4(rp[0], guides[0]);
  torch::Tensor s8 = lsfe_8(rp[1], guides[1]);
  torch::Tensor s16 = dpc_16(rp[2], guides[2]);
  torch::Tensor s32 = dpc_32(rp[3], guides[3]);

  torch::Tensor t16 = s16 + top_down_32(s32, s16);
  torch::Tensor t8 = s8 + top_down_16(t16, s8);
  torch::Tensor t4 = s4 + top_down_8(t8, s4);

  torch::Tensor b8 = t8 + bottom_up_4(t4, t8);
  torch::Tensor b16 = t16 + bottom_up_8(b8, t16);
  torch::Tensor b32 = s32 + bottom_up_16(b16, s32);

  torch::Tensor merged =
      torch::cat({t4, resizeLike(b8, t4), resizeLike(b16, t4), resizeLike(b32, t4)}, 1);
  torch::Tensor logits = classifier(merged);
  return F::interpolate(logits, F::InterpolateFuncOptions()
                                    .size(std::vector<int64_t>{out_height, out_width})
                                    .mode(torch::kBilinear)
                                    .align_corners(false));
}

}  // namespace lps::inference

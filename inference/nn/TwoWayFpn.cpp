#include "inference/nn/TwoWayFpn.h"

namespace lps::inference {

namespace F = torch::nn::functional;

torch::Tensor resizeLike(const torch::Tensor& x, const torch::Tensor& like) {
  if (x.size(2) == like.size(2) && x.size(3) == like.size(3)) return x;
  return F::interpolate(x, F::InterpolateFuncOptions()
                               .size(std::vector<int64_t>{like.size(2), like.size(3)})
                               .mode(torch::kBilinear)
                               .align_corners(false));
}

TwoWayFpnImpl::TwoWayFpnImpl(const TwoWayFpnOptions& o) {
  top_down_lateral = register_module("top_down_lateral", torch::nn::ModuleList());
  bottom_up_lateral = register_module("bottom_up_lateral", torch::nn::ModuleList());
  output = register_module("output", torch::nn::ModuleList());
  for (int64_t in : o.in_channels()) {
    top_down_lateral->push_back(ConvBnAct(ConvBnActOptions(in, o.out_channels(), 1)));
    bottom_up_lateral->push_back(ConvBnAct(ConvBnActOptions(in, o.out_channels(), 1)));
    output->push_back(ConvBnAct(ConvBnActOptions(o.out_channels(), o.out_channels(), 3)));
  }
}

std::vector<torch::Tensor> TwoWayFpnImpl::forward(const std::vector<torch::Tensor>& f) {
  TORCH_CHECK(f.size() == 4, "2-way FPN expects four feature maps");
  std::vector<torch::Tensor> top_down(4), bottom_up(4), out(4);
  for (int i = 3; i >= 0; --i) {
    top_down[i] = top_down_lateral[i]->as<ConvBnActImpl>()->forward(f[i]);
    if (i < 3) top_down[i] = top_down[i] + resizeLike(top_down[i + 1], top_down[i]);
  }
  for (int i = 0; i < 4; ++i) {
    bottom_up[i] = bottom_up_lateral[i]->as<ConvBnActImpl>()->forward(f[i]);
    if (i > 0) bottom_up[i] = bottom_up[i] + resizeLike(bottom_up[i - 1], bottom_up[i]);
  }
  for (int i = 0; i < 4; ++i) {
    out[i] = output[i]->as<ConvBnActImpl>()->forward(top_down[i] + bottom_up[i]);
  }
  return out;
}

}  // namespace lps::inference

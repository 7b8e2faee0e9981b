#pragma once
// Distance-dependent semantic head: RDPC at x32 and x16, RLSFE at x8 and x4 (each guided by the
// range features of its scale), mismatch-correction modules aggregating top-down (x32 -> x4) and
// then bottom-up (x4 -> x32, the path augmentation), all four scales resized to x4 and
// concatenated, a 1x1 classifier and a bilinear upsampling to the input size.

#include <torch/nn.h>

#include <array>
#include <vector>

#include "inference/nn/MismatchCorrection.h"
#include "inference/nn/RangeGuidedDpc.h"
#include "inference/nn/RangeGuidedLsfe.h"
#include "inference/nn/TwoWayFpn.h"

namespace lps::inference {

struct SemanticHeadOptions {
  SemanticHeadOptions(int64_t in, PyramidChannels guide, int64_t classes)
      : in_channels_(in), guide_channels_(guide), num_classes_(classes) {}
  TORCH_ARG(int64_t, in_channels);
  TORCH_ARG(PyramidChannels, guide_channels);  // x4, x8, x16, x32
  TORCH_ARG(int64_t, num_classes);
  TORCH_ARG(int64_t, dpc_channels) = 256;
  TORCH_ARG(int64_t, dpc_range_channels) = 128;
  TORCH_ARG(int64_t, lsfe_channels) = 256;
  TORCH_ARG(int64_t, lsfe_out_channels) = 128;
  TORCH_ARG(double, rlsfe_max_dilation) = 3.0;
  TORCH_ARG(double, rdpc_max_dilation) = 24.0;
  TORCH_ARG(bool, range_guided) = true;
};

class SemanticHeadImpl : public torch::nn::Module {
 public:
  explicit SemanticHeadImpl(const SemanticHeadOptions& options);
  // rp, guides: x4..x32. Returns B x num_classes x out_height x out_width logits.
  torch::Tensor forward(const std::vector<torch::Tensor>& rp,
                        const std::vector<torch::Tensor>& guides, int64_t out_height,
                        int64_t out_width);

  RangeGuidedLsfe lsfe_4{nullptr}, lsfe_8{nullptr};
  RangeGuidedDpc dpc_16{nullptr}, dpc_32{nullptr};
  MismatchCorrection top_down_32{nullptr}, top_down_16{nullptr}, top_down_8{nullptr};
  MismatchCorrection bottom_up_4{nullptr}, bottom_up_8{nullptr}, bottom_up_16{nullptr};
  torch::nn::Conv2d classifier{nullptr};
};
TORCH_MODULE(SemanticHead);

}  // namespace lps::inference

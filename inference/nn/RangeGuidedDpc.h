#pragma once
// RDPC (paper Fig. components c): branch A, a 3x3 separable conv at dilation (1,6), splits into
// separable convs at (1,1), (6,21), (18,15) -> (6,3), its own identity, and a range-guided
// branch (D_max 24, half the channels) concatenated with the parallel range-guided branch B on
// the input. Six parallel outputs (6 x 256 = 1536 channels at the paper's widths) -> 1x1 conv.
// With range guidance off it is the original 5-branch DPC.

#include <torch/nn.h>

#include "inference/nn/ConvBnAct.h"
#include "inference/nn/RangeGuidedSeparableConv.h"

namespace lps::inference {

struct DpcOptions {
  DpcOptions(int64_t in, int64_t guide) : in_channels_(in), guide_channels_(guide) {}
  TORCH_ARG(int64_t, in_channels);
  TORCH_ARG(int64_t, guide_channels);
  TORCH_ARG(int64_t, channels) = 256;
  TORCH_ARG(int64_t, range_channels) = 128;
  TORCH_ARG(int64_t, out_channels) = 256;
  TORCH_ARG(double, max_dilation) = 24.0;
  TORCH_ARG(bool, range_guided) = true;
};

class RangeGuidedDpcImpl : public torch::nn::Module {
 public:
  explicit RangeGuidedDpcImpl(const DpcOptions& options);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& guide);
  // Channels entering the final 1x1 conv.
  int64_t concatChannels() const { return concat_channels_; }

  SeparableConv branch_a{nullptr};                   // (1, 6)
  SeparableConv rate_1_1{nullptr};                   // (1, 1)
  SeparableConv rate_6_21{nullptr};                  // (6, 21)
  SeparableConv rate_18_15{nullptr};                 // (18, 15)
  SeparableConv rate_6_3{nullptr};                   // (6, 3) after (18, 15)
  RangeGuidedSeparableConv branch_b{nullptr};        // on the input
  RangeGuidedSeparableConv guided_after_a{nullptr};  // on branch A
  ConvBnAct project{nullptr};

 private:
  int64_t concat_channels_ = 0;
};
TORCH_MODULE(RangeGuidedDpc);

}  // namespace lps::inference

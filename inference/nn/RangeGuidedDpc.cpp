#include "inference/nn/RangeGuidedDpc.h"

namespace lps::inference {

namespace {

SeparableConv dilatedSeparable(int64_t in, int64_t out, int64_t rate_h, int64_t rate_w) {
  return SeparableConv(SeparableConvOptions(in, out).dilation_h(rate_h).dilation_w(rate_w));
}

}  // namespace

RangeGuidedDpcImpl::RangeGuidedDpcImpl(const DpcOptions& o) {
  const int64_t c = o.channels();
  branch_a = register_module("branch_a", dilatedSeparable(o.in_channels(), c, 1, 6));
  rate_1_1 = register_module("rate_1_1", dilatedSeparable(c, c, 1, 1));
  rate_6_21 = register_module("rate_6_21", dilatedSeparable(c, c, 6, 21));
  rate_18_15 = register_module("rate_18_15", dilatedSeparable(c, c, 18, 15));
  rate_6_3 = register_module("rate_6_3", dilatedSeparable(c, c, 6, 3));
  concat_channels_ = 5 * c;
  if (o.range_guided()) {
    branch_b = register_module(
        "branch_b",
        RangeGuidedSeparableConv(
            RangeGuidedConvOptions(o.in_channels(), o.range_channels(), o.guide_channels())
                .max_dilation(o.max_dilation())));
    guided_after_a = register_module(
        "guided_after_a",
        RangeGuidedSeparableConv(RangeGuidedConvOptions(c, o.range_channels(), o.guide_channels())
                                     .max_dilation(o.max_dilation())));
    concat_channels_ += 2 * o.range_channels();
  }
  project = register_module("project",
                            ConvBnAct(ConvBnActOptions(concat_channels_, o.out_channels(), 1)));
}

torch::Tensor RangeGuidedDpcImpl::forward(const torch::Tensor& x, const torch::Tensor& guide) {
  torch::Tensor a = branch_a(x);
  torch::Tensor far = rate_18_15(a);
  std::vector<torch::Tensor> branches = {a, rate_1_1(a), rate_6_21(a), far, rate_6_3(far)};
  if (branch_b) {
    branches.push_back(torch::cat({guided_after_a(a, guide), branch_b(x, guide)}, 1));
  }
  return project(torch::cat(branches, 1));
}

}  // namespace lps::inference

// Range-guided depth-wise atrous convolution against torch's dilated depth-wise conv.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "inference/nn/RangeGuidedSeparableConv.h"

namespace lps::inference {
namespace {

class ConstantDilation : public ::testing::TestWithParam<int> {};

TEST_P(ConstantDilation, EqualsDilatedDepthwiseConvolution) {
  const int d = GetParam();
  torch::manual_seed(3);
  const int64_t c = 4;
  torch::Tensor x = torch::randn({2, c, 9, 13});
  torch::Tensor weight = torch::randn({c, 1, 3, 3});
  torch::Tensor dilation = torch::full({2, 1, 9, 13}, static_cast<float>(d));
  torch::Tensor got = depthwiseAtPixelDilation(x, dilation, weight);
  torch::Tensor want = torch::conv2d(x, weight, {}, 1, d, d, c);
  EXPECT_TRUE(torch::allclose(got, want, 1e-4, 1e-4))
      << "max difference " << (got - want).abs().max().item<float>();
}

INSTANTIATE_TEST_SUITE_P(IntegerDilations, ConstantDilation, ::testing::Values(1, 2, 3, 5));

TEST(RangeGuidedConv, FractionalDilationInterpolatesBilinearly) {
  // One channel, centre tap weight 0, right tap weight 1: output = x(y, x + d).
  torch::Tensor x = torch::arange(20, torch::kFloat).view({1, 1, 4, 5});
  torch::Tensor weight = torch::zeros({1, 1, 3, 3});
  weight[0][0][1][2] = 1;
  torch::Tensor dilation = torch::full({1, 1, 4, 5}, 1.5f);
  torch::Tensor y = depthwiseAtPixelDilation(x, dilation, weight);
  // Pixel (1, 1): x(1, 2.5) = (7 + 8) / 2; pixel (1, 3): x(1, 4.5) half outside -> 9 / 2.
  EXPECT_NEAR(y[0][0][1][1].item<float>(), 7.5f, 1e-4);
  EXPECT_NEAR(y[0][0][1][3].item<float>(), 4.5f, 1e-4);
}

TEST(RangeGuidedConv, DilationStaysWithinBounds) {
  RangeGuidedSeparableConv conv(RangeGuidedConvOptions(8, 16, 4).max_dilation(24));
  torch::NoGradGuard no_grad;
  torch::Tensor guide = torch::randn({1, 4, 6, 10}) * 100;
  torch::Tensor d = conv->dilation(guide);
  EXPECT_GE(d.min().item<float>(), 1.f);
  EXPECT_LE(d.max().item<float>(), 24.f);
  conv->eval();
  EXPECT_EQ(conv(torch::randn({1, 8, 6, 10}), guide).sizes(), (std::vector<int64_t>{1, 16, 6, 10}));
}

}  // namespace
}  // namespace lps::inference

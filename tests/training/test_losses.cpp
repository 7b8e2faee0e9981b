#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <set>

#include "inference/losses/PeripheryLoss.h"
#include "inference/losses/SemanticLosses.h"

namespace lps::inference {
namespace {

// Brute-force Jaccard loss 1 - IoU per class present in the target, averaged.
double bruteForceJaccardLoss(const std::vector<int>& pred, const std::vector<int>& gt,
                             int classes) {
  double sum = 0;
  int present = 0;
  for (int c = 1; c < classes; ++c) {
    int inter = 0, uni = 0, in_gt = 0;
    for (std::size_t i = 0; i < gt.size(); ++i) {
      if (gt[i] == 0) continue;
      const bool a = pred[i] == c, b = gt[i] == c;
      inter += a && b;
      uni += a || b;
      in_gt += b;
    }
    if (in_gt == 0) continue;
    ++present;
    sum += 1.0 - static_cast<double>(inter) / uni;
  }
  return present ? sum / present : 0.0;
}

TEST(LovaszSoftmax, OneHotPredictionsGiveOneMinusIoU) {
  torch::manual_seed(3);
  for (int trial = 0; trial < 20; ++trial) {
    const int C = 4, H = 3, W = 5;
    const auto gt = torch::randint(0, C, {1, H, W}, torch::kLong);
    const auto pred = torch::randint(1, C, {1, H, W}, torch::kLong);
    const auto probs = torch::one_hot(pred, C).permute({0, 3, 1, 2}).to(torch::kDouble);
    const double loss = lovaszSoftmax(probs, gt).item<double>();
    std::vector<int> p(pred.data_ptr<int64_t>(), pred.data_ptr<int64_t>() + H * W);
    std::vector<int> g(gt.data_ptr<int64_t>(), gt.data_ptr<int64_t>() + H * W);
    EXPECT_NEAR(loss, bruteForceJaccardLoss(p, g, C), 1e-12) << "trial " << trial;
  }
}

TEST(LovaszSoftmax, PerfectPredictionIsZeroAndGradientsFlow) {
  const auto gt = torch::tensor({1, 2, 2, 0, 1, 1}, torch::kLong).reshape({1, 2, 3});
  const auto perfect = torch::one_hot(gt, 3).permute({0, 3, 1, 2}).to(torch::kDouble);
  EXPECT_NEAR(lovaszSoftmax(perfect, gt).item<double>(), 0.0, 1e-12);
  auto logits = torch::randn({1, 3, 2, 3}, torch::dtype(torch::kDouble).requires_grad(true));
  lovaszSoftmax(torch::softmax(logits, 1), gt).backward();
  EXPECT_GT(logits.grad().abs().sum().item<double>(), 0.0);
}

TEST(WeightedLogLoss, MatchesAHandComputation) {
  auto logits = torch::tensor({{0.5, 2.0, -1.0}, {1.0, 0.0, 3.0}, {0.0, 0.0, 0.0}, {2.0, 1.0, 0.0}},
                              torch::kDouble)  // 4 pixels x 3 classes
                    .t()
                    .reshape({1, 3, 2, 2});
  const auto target = torch::tensor({1, 2, 0, 1}, torch::kLong).reshape({1, 2, 2});
  const auto weights = torch::tensor({0.0, 2.0, 0.5}, torch::kDouble);
  auto nll = [](std::vector<double> z, int c) {
    double m = *std::max_element(z.begin(), z.end()), s = 0;
    for (double v : z) s += std::exp(v - m);
    return -(z[c] - m - std::log(s));
  };
  const double l0 = 2.0 * nll({0.5, 2.0, -1.0}, 1), l1 = 0.5 * nll({1.0, 0.0, 3.0}, 2),
               l3 = 2.0 * nll({2.0, 1.0, 0.0}, 1);
  EXPECT_NEAR(weightedLogLoss(logits, target, weights).item<double>(), (l0 + l1 + l3) / 3, 1e-12);
  // OHEM keeps the hardest third (1 of the 3 valid pixels).
  const double hardest = std::max({l0, l1, l3});
  EXPECT_NEAR(weightedLogLoss(logits, target, weights, WeightedLogLossOptions().ohemFraction(0.34))
                  .item<double>(),
              hardest, 1e-12);
}

TEST(ClassWeights, InverseFrequency) {
  const auto w = classWeightsFromFrequencies({10, 30, 60}, 0, 0.0);
  EXPECT_FLOAT_EQ(w[0], 0.f);
  EXPECT_FLOAT_EQ(w[1], 100.f / 30.f);
  EXPECT_FLOAT_EQ(w[2], 100.f / 60.f);
}

// One instance, a 1 x 4 strip: pixels 0-1 inside; pixel 2 outside 3 m farther; pixel 3 empty.
TEST(PeripheryLoss, HandWorkedValue) {
  const auto range = torch::tensor({{10.0, 10.0, 13.0, 0.0}}, torch::kDouble);
  const auto mask = torch::tensor({{{true, true, false, false}}});
  const auto p = torch::tensor({{{0.9, 0.8, 0.25, 0.1}}}, torch::kDouble);
  const double loss =
      peripheryLoss(p, mask, range, PeripheryLossOptions().rangeScale(1.0)).item<double>();
  // Border pixels: 0 (image edge above/below/left) and 1; only pixel 1 has an outside neighbour
  // with a point (pixel 2): 0.8 * (1 - 0.25) * 9. |B| = 2.
  EXPECT_NEAR(loss, -(0.8 * 0.75 * 9.0) / 2.0, 1e-12);
}

TEST(PeripheryLoss, FiniteDifferenceGradient) {
  torch::manual_seed(5);
  const int I = 2, H = 4, W = 5;
  auto range = torch::rand({H, W}, torch::kDouble) * 20 + 1;
  range.index_put_({0, 0}, 0.0);
  auto mask = torch::zeros({I, H, W}, torch::kBool);
  mask.index_put_({0, torch::indexing::Slice(1, 3), torch::indexing::Slice(1, 3)}, true);
  mask.index_put_({1, torch::indexing::Slice(0, 2), torch::indexing::Slice(3, 5)}, true);
  auto logits = torch::randn({I + 1, H, W}, torch::kDouble);
  auto f = [&](const torch::Tensor& z) {
    const auto probs = torch::softmax(z, 0).slice(0, 0, I);
    return peripheryLoss(probs, mask, range);
  };
  auto z = logits.clone().requires_grad_(true);
  f(z).backward();
  const auto grad = z.grad();
  const double eps = 1e-6;
  for (int64_t i = 0; i < logits.numel(); ++i) {
    auto plus = logits.clone(), minus = logits.clone();
    plus.view(-1)[i] += eps;
    minus.view(-1)[i] -= eps;
    const double numeric = (f(plus).item<double>() - f(minus).item<double>()) / (2 * eps);
    EXPECT_NEAR(grad.view(-1)[i].item<double>(), numeric, 1e-6) << "element " << i;
  }
}

}  // namespace
}  // namespace lps::inference

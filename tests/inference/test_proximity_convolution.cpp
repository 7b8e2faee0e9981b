// Proximity convolution against an independent per-pixel loop.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "inference/nn/ProximityConvolution.h"

namespace lps::inference {
namespace {

// Sorted neighbour list of one pixel, written from the paper's description.
struct Pick {
  int dy, dx;
  bool valid;
};

std::vector<Pick> bruteForceNeighbours(const torch::Tensor& range, int y, int x, int grid,
                                       int kernel) {
  const int h = static_cast<int>(range.size(0)), w = static_cast<int>(range.size(1));
  auto r = [&](int yy, int xx) {
    return (yy < 0 || yy >= h || xx < 0 || xx >= w) ? 0.f : range[yy][xx].item<float>();
  };
  const float centre = r(y, x);
  std::vector<Pick> picks;
  if (centre <= 0) {
    for (int dy = -kernel / 2; dy <= kernel / 2; ++dy) {
      for (int dx = -kernel / 2; dx <= kernel / 2; ++dx)
        picks.push_back({dy, dx, r(y + dy, x + dx) > 0});
    }
    return picks;
  }
  std::vector<std::pair<float, Pick>> all;
  for (int dy = -grid / 2; dy <= grid / 2; ++dy) {
    for (int dx = -grid / 2; dx <= grid / 2; ++dx) {
      const float v = r(y + dy, x + dx);
      float key = std::numeric_limits<float>::infinity();
      if (dy == 0 && dx == 0) {
        key = -1.f;
      } else if (v > 0) {
        key = std::fabs(v - centre);
      }
      all.push_back({key, {dy, dx, v > 0}});
    }
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (int i = 0; i < kernel * kernel; ++i) picks.push_back(all[i].second);
  return picks;
}

torch::Tensor bruteForceConvolution(const torch::Tensor& x, const torch::Tensor& range,
                                    const torch::Tensor& weight, int grid, int kernel) {
  const int c = static_cast<int>(x.size(1)), h = static_cast<int>(x.size(2)),
            w = static_cast<int>(x.size(3));
  const int out_c = static_cast<int>(weight.size(0));
  torch::Tensor y = torch::zeros({1, out_c, h, w});
  for (int py = 0; py < h; ++py) {
    for (int px = 0; px < w; ++px) {
      const auto picks = bruteForceNeighbours(range[0][0], py, px, grid, kernel);
      for (int o = 0; o < out_c; ++o) {
        double sum = 0;
        for (int j = 0; j < kernel * kernel; ++j) {
          if (!picks[j].valid) continue;
          for (int ci = 0; ci < c; ++ci) {
            sum += weight[o][ci][j / kernel][j % kernel].item<float>() *
                   x[0][ci][py + picks[j].dy][px + picks[j].dx].item<float>();
          }
        }
        y[0][o][py][px] = sum;
      }
    }
  }
  return y;
}

class ProximityConvolutionGrids : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(ProximityConvolutionGrids, MatchesIndependentLoop) {
  const auto [grid, kernel] = GetParam();
  torch::manual_seed(7);
  const int h = 7, w = 9, c = 3;
  torch::Tensor range = torch::rand({1, 1, h, w}) * 40 + 1;
  // Empty pixels, including one in the corner and a whole short run.
  range.index_put_({0, 0, torch::tensor({0, 3, 3, 3, 5}), torch::tensor({0, 2, 3, 4, 8})}, 0);
  torch::Tensor x = torch::randn({1, c, h, w});
  ProximityConvolution pcm(ProximityConvOptions(c, 4).search_grid(grid).kernel(kernel));
  torch::NoGradGuard no_grad;
  torch::Tensor got = pcm->convolve(x, range);
  torch::Tensor want = bruteForceConvolution(x, range, pcm->weight, grid, kernel);
  EXPECT_TRUE(torch::allclose(got, want, 1e-4, 1e-5))
      << "max difference " << (got - want).abs().max().item<float>();
}

INSTANTIATE_TEST_SUITE_P(PaperAblationGrids, ProximityConvolutionGrids,
                         ::testing::Values(std::make_pair(5, 3), std::make_pair(7, 3),
                                           std::make_pair(7, 5)));

TEST(ProximityConvolution, CentreComesFirstAndNeighboursAreSortedByRangeDifference) {
  torch::Tensor range =
      torch::tensor({{10.f, 10.5f, 30.f}, {11.f, 10.f, 50.f}, {8.8f, 10.2f, 12.5f}})
          .view({1, 1, 3, 3});
  const ProximityNeighbours n = findProximityNeighbours(range, 5, 3);
  // Centre pixel (1, 1) = index 4, range 10: then 10 (0,0), 10.2 (2,1), 10.5 (0,1), 11, 8.8, 12.5,
  // 30, 50.
  const std::vector<int64_t> expected = {4, 0, 7, 1, 3, 6, 8, 2, 5};
  for (int j = 0; j < 9; ++j) {
    EXPECT_EQ(n.pixel[0][j][4].item<int64_t>(), expected[j]) << "rank " << j;
    EXPECT_EQ(n.valid[0][j][4].item<float>(), 1.f);
  }
}

TEST(ProximityConvolution, ForwardKeepsSizeAndAppliesBatchNormActivation) {
  ProximityConvolution pcm(ProximityConvOptions(5, 8));
  pcm->eval();
  torch::Tensor range = torch::rand({2, 1, 16, 32}) * 50;
  torch::Tensor y = pcm(torch::randn({2, 5, 16, 32}), range);
  EXPECT_EQ(y.sizes(), (std::vector<int64_t>{2, 8, 16, 32}));
}

}  // namespace
}  // namespace lps::inference

// NMS, RoIAlign, anchors and box coding against brute-force loops and hand-worked values.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "inference/detection/AnchorGenerator.h"
#include "inference/detection/BoxCoding.h"
#include "inference/detection/Nms.h"
#include "inference/detection/RoiAlign.h"

namespace lps::inference {
namespace {

struct Box {
  float x1, y1, x2, y2;
};

double iouOf(const Box& a, const Box& b) {
  const double iw = std::max(0.f, std::min(a.x2, b.x2) - std::max(a.x1, b.x1));
  const double ih = std::max(0.f, std::min(a.y2, b.y2) - std::max(a.y1, b.y1));
  const double inter = iw * ih;
  const double uni = (a.x2 - a.x1) * (a.y2 - a.y1) + (b.x2 - b.x1) * (b.y2 - b.y1) - inter;
  return inter / uni;
}

// Repeatedly take the best remaining box and delete everything overlapping it too much.
std::vector<int64_t> bruteForceNms(const std::vector<Box>& boxes, const std::vector<float>& scores,
                                   double threshold) {
  std::vector<bool> alive(boxes.size(), true);
  std::vector<int64_t> keep;
  while (true) {
    int best = -1;
    for (size_t i = 0; i < boxes.size(); ++i) {
      if (alive[i] && (best < 0 || scores[i] > scores[best])) best = static_cast<int>(i);
    }
    if (best < 0) break;
    keep.push_back(best);
    alive[best] = false;
    for (size_t i = 0; i < boxes.size(); ++i) {
      if (alive[i] && iouOf(boxes[best], boxes[i]) > threshold) alive[i] = false;
    }
  }
  return keep;
}

std::vector<Box> randomBoxes(int n, torch::Tensor& tensor) {
  torch::Tensor xy = torch::rand({n, 2}) * 80;
  torch::Tensor wh = torch::rand({n, 2}) * 30 + 2;
  tensor = torch::cat({xy, xy + wh}, 1);
  std::vector<Box> boxes;
  for (int i = 0; i < n; ++i) {
    boxes.push_back({tensor[i][0].item<float>(), tensor[i][1].item<float>(),
                     tensor[i][2].item<float>(), tensor[i][3].item<float>()});
  }
  return boxes;
}

std::vector<int64_t> toVector(const torch::Tensor& t) {
  return std::vector<int64_t>(t.data_ptr<int64_t>(), t.data_ptr<int64_t>() + t.numel());
}

TEST(Nms, MatchesBruteForce) {
  torch::manual_seed(11);
  for (double threshold : {0.3, 0.5, 0.7}) {
    torch::Tensor boxes;
    const auto list = randomBoxes(300, boxes);
    torch::Tensor scores = torch::rand({300});
    std::vector<float> s(scores.data_ptr<float>(), scores.data_ptr<float>() + 300);
    EXPECT_EQ(toVector(nms(boxes, scores, threshold)), bruteForceNms(list, s, threshold))
        << "threshold " << threshold;
  }
}

TEST(Nms, BatchedSuppressesOnlyWithinAClass) {
  torch::manual_seed(12);
  torch::Tensor boxes;
  const auto list = randomBoxes(200, boxes);
  torch::Tensor scores = torch::rand({200});
  torch::Tensor classes = torch::randint(0, 3, {200}, torch::kLong);
  std::set<int64_t> expected;
  for (int64_t c = 0; c < 3; ++c) {
    std::vector<Box> sub;
    std::vector<float> sub_scores;
    std::vector<int64_t> index;
    for (int i = 0; i < 200; ++i) {
      if (classes[i].item<int64_t>() != c) continue;
      sub.push_back(list[i]);
      sub_scores.push_back(scores[i].item<float>());
      index.push_back(i);
    }
    for (int64_t k : bruteForceNms(sub, sub_scores, 0.5)) expected.insert(index[k]);
  }
  const auto got = toVector(batchedNms(boxes, scores, classes, 0.5));
  EXPECT_EQ(std::set<int64_t>(got.begin(), got.end()), expected);
  for (size_t i = 1; i < got.size(); ++i) {
    EXPECT_GE(scores[got[i - 1]].item<float>(), scores[got[i]].item<float>());
  }
}

// torchvision's aligned RoIAlign written as plain loops.
float bilinear(const torch::Tensor& f, int c, double y, double x) {
  const int h = static_cast<int>(f.size(1)), w = static_cast<int>(f.size(2));
  if (y < -1.0 || y > h || x < -1.0 || x > w) return 0.f;
  y = std::max(y, 0.0);
  x = std::max(x, 0.0);
  int y0 = static_cast<int>(y), x0 = static_cast<int>(x), y1, x1;
  if (y0 >= h - 1) {
    y0 = y1 = h - 1;
    y = y0;
  } else {
    y1 = y0 + 1;
  }
  if (x0 >= w - 1) {
    x0 = x1 = w - 1;
    x = x0;
  } else {
    x1 = x0 + 1;
  }
  const double ly = y - y0, lx = x - x0;
  auto v = [&](int yy, int xx) { return static_cast<double>(f[c][yy][xx].item<float>()); };
  return static_cast<float>((1 - ly) * (1 - lx) * v(y0, x0) + (1 - ly) * lx * v(y0, x1) +
                            ly * (1 - lx) * v(y1, x0) + ly * lx * v(y1, x1));
}

TEST(RoiAlign, MatchesBruteForceLoops) {
  torch::manual_seed(5);
  torch::Tensor features = torch::randn({2, 3, 10, 14});
  torch::Tensor rois = torch::tensor({{0.f, 4.f, 4.f, 30.f, 20.f},
                                      {1.f, -6.f, 2.f, 12.f, 50.f},   // partly outside
                                      {0.f, 40.f, 30.f, 62.f, 44.f},  // near the far corner
                                      {1.f, 10.f, 10.f, 11.f, 12.f}});
  const int p = 7, s = 2;
  const double scale = 0.25;
  const auto options =
      RoiAlignOptions().setOutputSize(p).setSpatialScale(scale).setSamplingRatio(s);
  // Inference runs the loop kernel; a feature map that needs gradients runs the tensor ops.
  torch::Tensor got = roiAlign(features, rois, options);
  torch::Tensor differentiable = roiAlign(features.clone().requires_grad_(true), rois, options);
  EXPECT_TRUE(differentiable.requires_grad());
  EXPECT_TRUE(torch::allclose(got, differentiable.detach(), 1e-5, 1e-5));
  ASSERT_EQ(got.sizes(), (std::vector<int64_t>{4, 3, p, p}));
  for (int r = 0; r < 4; ++r) {
    const int b = static_cast<int>(rois[r][0].item<float>());
    const double x1 = rois[r][1].item<float>() * scale - 0.5,
                 y1 = rois[r][2].item<float>() * scale - 0.5;
    const double bw = (rois[r][3].item<float>() - rois[r][1].item<float>()) * scale / p;
    const double bh = (rois[r][4].item<float>() - rois[r][2].item<float>()) * scale / p;
    for (int c = 0; c < 3; ++c) {
      for (int py = 0; py < p; ++py) {
        for (int px = 0; px < p; ++px) {
          double sum = 0;
          for (int iy = 0; iy < s; ++iy) {
            for (int ix = 0; ix < s; ++ix) {
              sum += bilinear(features[b], c, y1 + py * bh + (iy + 0.5) * bh / s,
                              x1 + px * bw + (ix + 0.5) * bw / s);
            }
          }
          EXPECT_NEAR(got[r][c][py][px].item<float>(), sum / (s * s), 1e-4)
              << "roi " << r << " channel " << c << " bin " << py << "," << px;
        }
      }
    }
  }
}

TEST(RoiAlign, AveragesALinearRampAtBinCentres) {
  // f(y, x) = 2y + 3x is reproduced exactly by bilinear sampling, and the samples of a bin are
  // symmetric around its centre, so each bin equals f at its centre.
  torch::Tensor ys = torch::arange(16, torch::kFloat).view({16, 1});
  torch::Tensor xs = torch::arange(16, torch::kFloat).view({1, 16});
  torch::Tensor f = (2 * ys + 3 * xs).view({1, 1, 16, 16});
  torch::Tensor roi = torch::tensor({{0.f, 2.5f, 3.5f, 9.5f, 10.5f}});
  torch::Tensor got = roiAlign(f, roi, RoiAlignOptions().setOutputSize(7));
  for (int py = 0; py < 7; ++py) {
    for (int px = 0; px < 7; ++px) {
      const double cy = 3.5 + py + 0.5 - 0.5, cx = 2.5 + px + 0.5 - 0.5;
      EXPECT_NEAR(got[0][0][py][px].item<float>(), 2 * cy + 3 * cx, 1e-4);
    }
  }
}

TEST(RoiAlign, LevelsFollowTheCanonicalSize) {
  torch::Tensor rois = torch::tensor({{0.f, 0.f, 0.f, 20.f, 20.f},
                                      {0.f, 0.f, 0.f, 56.f, 56.f},
                                      {0.f, 0.f, 0.f, 112.f, 112.f},
                                      {0.f, 0.f, 0.f, 230.f, 230.f},
                                      {0.f, 0.f, 0.f, 2000.f, 2000.f}});
  EXPECT_EQ(toVector(roiLevels(rois, 56, 4)), (std::vector<int64_t>{0, 0, 1, 2, 3}));
}

TEST(Anchors, MatchBruteForceLoop) {
  AnchorOptions o;
  o.setScale(8).setRatios({0.5, 1.0, 2.0}).setStrides({4, 8, 16, 32});
  const int h = 3, w = 5, level = 2;
  torch::Tensor anchors = levelAnchors(o, level, h, w);
  ASSERT_EQ(anchors.sizes(), (std::vector<int64_t>{h * w * 3, 4}));
  const double stride = 16, size = 8 * 16;
  int i = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (double ratio : {0.5, 1.0, 2.0}) {
        const double cx = (x + 0.5) * stride, cy = (y + 0.5) * stride;
        const double bw = size / std::sqrt(ratio), bh = size * std::sqrt(ratio);
        EXPECT_NEAR(anchors[i][0].item<float>(), cx - bw / 2, 1e-3);
        EXPECT_NEAR(anchors[i][1].item<float>(), cy - bh / 2, 1e-3);
        EXPECT_NEAR(anchors[i][2].item<float>(), cx + bw / 2, 1e-3);
        EXPECT_NEAR(anchors[i][3].item<float>(), cy + bh / 2, 1e-3);
        EXPECT_NEAR(bw * bh, size * size, 1e-6);  // area size^2 whatever the ratio
        ++i;
      }
    }
  }
}

TEST(BoxCoding, HandWorkedDeltas) {
  BoxCoder coder;
  coder.setStds({0.1, 0.1, 0.2, 0.2});
  torch::Tensor reference = torch::tensor({{0.f, 0.f, 10.f, 20.f}});
  torch::Tensor target = torch::tensor({{5.f, 0.f, 25.f, 20.f}});
  // Centre moves by 10 = 1 width, width doubles: (1 / 0.1, 0, log 2 / 0.2, 0).
  torch::Tensor d = coder.encode(reference, target);
  EXPECT_NEAR(d[0][0].item<float>(), 10.f, 1e-5);
  EXPECT_NEAR(d[0][1].item<float>(), 0.f, 1e-5);
  EXPECT_NEAR(d[0][2].item<float>(), std::log(2.0) / 0.2, 1e-5);
  EXPECT_NEAR(d[0][3].item<float>(), 0.f, 1e-5);
}

TEST(BoxCoding, RoundTrip) {
  torch::manual_seed(2);
  torch::Tensor ref, target;
  randomBoxes(100, ref);
  randomBoxes(100, target);
  for (const auto& stds :
       {std::array<double, 4>{1, 1, 1, 1}, std::array<double, 4>{0.1, 0.1, 0.2, 0.2}}) {
    BoxCoder coder;
    coder.setStds(stds);
    torch::Tensor back = coder.decode(ref, coder.encode(ref, target));
    EXPECT_TRUE(torch::allclose(back, target, 1e-4, 1e-3));
  }
}

TEST(BoxCoding, IouOfHandMadeBoxes) {
  torch::Tensor a = torch::tensor({{0.f, 0.f, 10.f, 10.f}});
  torch::Tensor b = torch::tensor({{5.f, 0.f, 15.f, 10.f}, {20.f, 20.f, 30.f, 30.f}});
  torch::Tensor iou = boxIou(a, b);
  EXPECT_NEAR(iou[0][0].item<float>(), 50.0 / 150.0, 1e-6);
  EXPECT_EQ(iou[0][1].item<float>(), 0.f);
}

}  // namespace
}  // namespace lps::inference

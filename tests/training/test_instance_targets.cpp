#include <gtest/gtest.h>
#include <torch/torch.h>

#include "inference/detection/BoxCoding.h"
#include "inference/losses/InstanceLosses.h"
#include "inference/losses/InstanceTargets.h"

namespace lps::inference {
namespace {

TEST(InstancesFromPanoptic, BoxesAndMasksOfAHandMadeImage) {
  // 4 x 6 image: car (class 1) instance 3 in a 2 x 2 block; person (6) instance 1 in one column;
  // road (9) pixels with an instance id must be ignored (stuff).
  auto semantic = torch::full({4, 6}, 9, torch::kLong);
  auto instance = torch::zeros({4, 6}, torch::kLong);
  semantic.index_put_({torch::indexing::Slice(1, 3), torch::indexing::Slice(0, 2)}, 1);
  instance.index_put_({torch::indexing::Slice(1, 3), torch::indexing::Slice(0, 2)}, 3);
  semantic.index_put_({torch::indexing::Slice(0, 4), 5}, 6);
  instance.index_put_({torch::indexing::Slice(0, 4), 5}, 1);
  instance.index_put_({0, 0}, 7);  // road with an id: not a thing
  const auto gt = instancesFromPanoptic(semantic, instance, {1, 2, 3, 4, 5, 6, 7, 8});
  ASSERT_EQ(gt.size(), 2);
  EXPECT_TRUE(gt.boxes[0].equal(torch::tensor({0.f, 1.f, 2.f, 3.f})));
  EXPECT_TRUE(gt.boxes[1].equal(torch::tensor({5.f, 0.f, 6.f, 4.f})));
  EXPECT_EQ(gt.things[0].item<int64_t>(), 0);
  EXPECT_EQ(gt.things[1].item<int64_t>(), 5);
  EXPECT_EQ(gt.masks[0].sum().item<float>(), 4.f);
  EXPECT_EQ(gt.masks[1].sum().item<float>(), 4.f);
  EXPECT_EQ(instancesFromPanoptic(semantic, instance, {1, 6}, 5).size(), 0);
}

TEST(AssignByIou, MatchesABruteForceAssignment) {
  torch::manual_seed(11);
  const auto xy = torch::rand({200, 2}) * 50;
  const auto wh = torch::rand({200, 2}) * 20 + 2;
  const auto boxes = torch::cat({xy, xy + wh}, 1);
  const auto gt = boxes.slice(0, 0, 5) + 1.5;
  const auto a = assignByIou(boxes, gt, IouAssignerOptions());
  const auto iou = boxIou(boxes, gt);
  std::vector<double> gt_best(5, 0.0);
  for (int g = 0; g < 5; ++g)
    for (int i = 0; i < 200; ++i) gt_best[g] = std::max(gt_best[g], iou[i][g].item<double>());
  for (int i = 0; i < 200; ++i) {
    double best = -1;
    int arg = 0;
    bool low_quality = false;
    for (int g = 0; g < 5; ++g) {
      const double v = iou[i][g].item<double>();
      if (v > best) {
        best = v;
        arg = g;
      }
      if (v == gt_best[g] && gt_best[g] >= 0.3) low_quality = true;
    }
    const int expected = (best >= 0.7 || low_quality) ? 1 : (best < 0.3 ? 0 : -1);
    ASSERT_EQ(a.labels[i].item<int64_t>(), expected) << "box " << i;
    if (best >= 0.7) {
      EXPECT_EQ(a.matched[i].item<int64_t>(), arg);
    }
  }
  for (int g = 0; g < 5; ++g) {  // every GT's best box is positive
    if (gt_best[g] < 0.3) continue;
    bool found = false;
    for (int i = 0; i < 200; ++i)
      found |= a.labels[i].item<int64_t>() == 1 && iou[i][g].item<double>() == gt_best[g];
    EXPECT_TRUE(found) << "gt " << g;
  }
}

TEST(SampleBalanced, RespectsCountAndFraction) {
  torch::manual_seed(1);
  auto labels = torch::cat({torch::ones({300}, torch::kLong), torch::zeros({1000}, torch::kLong),
                            torch::full({50}, -1, torch::kLong)});
  const auto s = sampleBalanced(labels, 256, 0.25);
  EXPECT_EQ(s.eq(1).sum().item<int64_t>(), 64);
  EXPECT_EQ(s.eq(0).sum().item<int64_t>(), 192);
  EXPECT_TRUE((s.eq(1) & labels.ne(1)).sum().item<int64_t>() == 0);
  const auto few = sampleBalanced(torch::tensor({1, 0, 0, -1}, torch::kLong), 256, 0.5);
  EXPECT_EQ(few.ge(0).sum().item<int64_t>(), 3);  // fewer positives: negatives fill, all kept
}

TEST(InstanceHeadLosses, FiniteWithGradientsInEveryHead) {
  torch::manual_seed(2);
  const int64_t C = 16, H = 64, W = 128;
  InstanceHead head(InstanceHeadOptions(C, 3).box_hidden(64).mask_channels(16).mask_convs(1));
  std::vector<torch::Tensor> pyramid;
  for (int s : {4, 8, 16, 32}) pyramid.push_back(torch::randn({1, C, H / s, W / s}));
  GroundTruthInstances gt;
  gt.boxes = torch::tensor({{10.f, 8.f, 40.f, 30.f}, {70.f, 20.f, 90.f, 60.f}});
  gt.things = torch::tensor({0, 2}, torch::kLong);
  gt.masks = torch::zeros({2, H, W});
  gt.masks.index_put_({0, torch::indexing::Slice(8, 30), torch::indexing::Slice(10, 40)}, 1.f);
  gt.masks.index_put_({1, torch::indexing::Slice(20, 60), torch::indexing::Slice(70, 90)}, 1.f);
  const auto losses = instanceHeadLosses(*head, pyramid, {gt}, H, W);
  for (const auto& l :
       {losses.rpn_objectness, losses.rpn_box, losses.roi_class, losses.roi_box, losses.mask}) {
    EXPECT_TRUE(std::isfinite(l.item<double>()));
    EXPECT_GT(l.item<double>(), 0.0);
  }
  losses.total().backward();
  auto grad_norm = [](torch::nn::Module& m) {
    double s = 0;
    for (const auto& p : m.parameters())
      if (p.grad().defined()) s += p.grad().abs().sum().item<double>();
    return s;
  };
  EXPECT_GT(grad_norm(*head->rpn), 0.0);
  EXPECT_GT(grad_norm(*head->box_head), 0.0);
  EXPECT_GT(grad_norm(*head->mask_head), 0.0);
}

}  // namespace
}  // namespace lps::inference

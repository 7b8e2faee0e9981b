// Panoptic fusion on a hand-made 4 x 6 image whose answer is worked out pixel by pixel.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "inference/fusion/PanopticFusion.h"

namespace lps::inference {
namespace {

// Classes: 0 ignored, 1 car (thing), 2 road, 3 building, 4 pole (stuff).
struct HandMadeScene {
  torch::Tensor logits = torch::zeros({5, 4, 6});
  Detections detections;
  PanopticFusionClasses classes{{1}, {2, 3, 4}};

  HandMadeScene() {
    logits[3].slice(0, 0, 2).fill_(4);                 // building on rows 0-1
    logits[2].slice(0, 2, 4).fill_(4);                 // road on rows 2-3
    logits[1][0][5] = 9;                               // a car pixel no instance claims -> void
    logits[1].slice(0, 1, 3).slice(1, 1, 3).fill_(6);  // the car under detection 0
    logits[2][2][2] = 100;                             // road too strong for the car here
    logits[4][3][5] = 50;                              // a 1-pixel pole -> below min area
    // Detection 0: box over columns 1-2, rows 1-2, confident mask. Detection 1: the same box
    // (fully overlapping, skipped). Detection 2: below the confidence threshold.
    detections.boxes =
        torch::tensor({{1.f, 1.f, 3.f, 3.f}, {1.f, 1.f, 3.f, 3.f}, {3.f, 0.f, 5.f, 2.f}});
    detections.scores = torch::tensor({0.9f, 0.8f, 0.3f});
    detections.things = torch::zeros({3}, torch::kLong);
    detections.masks = torch::full({3, 28, 28}, 5.f);
  }
};

TEST(PanopticFusion, HandMadeCase) {
  HandMadeScene scene;
  ControlParameters controls;
  controls.setConfidenceThreshold(0.5).setOverlapThreshold(0.5).setMinStuffArea(3);
  const PanopticFusionResult r =
      fusePanoptic(scene.logits, scene.detections, scene.classes, controls);

  // Expected semantic (learning ids) and instance ids.
  const int64_t sem[4][6] = {
      {3, 3, 3, 3, 3, 0}, {3, 1, 1, 3, 3, 3}, {2, 1, 2, 2, 2, 2}, {2, 2, 2, 2, 2, 0}};
  const int64_t inst[4][6] = {
      {0, 0, 0, 0, 0, 0}, {0, 1, 1, 0, 0, 0}, {0, 1, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}};
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) {
      EXPECT_EQ(r.semantic[y][x].item<int64_t>(), sem[y][x]) << "pixel " << y << "," << x;
      EXPECT_EQ(r.instance[y][x].item<int64_t>(), inst[y][x]) << "pixel " << y << "," << x;
    }
  }
  ASSERT_EQ(r.instances.size(), 1u);
  EXPECT_EQ(r.instances[0].learning_class, 1);
  EXPECT_FLOAT_EQ(r.instances[0].score, 0.9f);
  EXPECT_EQ(r.instances[0].pixels, 3);
  EXPECT_EQ(r.instances[0].instance_id, 1);
}

TEST(PanopticFusion, LowOverlapThresholdOrHighConfidenceRemoveInstances) {
  HandMadeScene scene;
  ControlParameters strict;
  strict.setConfidenceThreshold(0.95).setMinStuffArea(0);
  auto r = fusePanoptic(scene.logits, scene.detections, scene.classes, strict);
  EXPECT_TRUE(r.instances.empty());
  // Without instances the car pixels (semantic argmax "car") become void.
  EXPECT_EQ(r.semantic[1][1].item<int64_t>(), 0);

  // A permissive overlap threshold keeps the second, identical detection; it loses every pixel
  // to the first (same fused logits, first in order) and therefore vanishes.
  ControlParameters overlap;
  overlap.setOverlapThreshold(1.0).setMinStuffArea(0);
  r = fusePanoptic(scene.logits, scene.detections, scene.classes, overlap);
  EXPECT_EQ(r.instances.size(), 1u);
}

TEST(PanopticFusion, SoftmaxThresholdLeavesUncertainPixelsUnlabelled) {
  HandMadeScene scene;
  ControlParameters controls;
  controls.setMinStuffArea(0).setSoftmaxThreshold(0.9);
  const auto r = fusePanoptic(scene.logits, scene.detections, scene.classes, controls);
  // Pixel (0, 0): logits (0, 0, 4, 0) over classes 1..4 -> softmax max 0.948, kept.
  EXPECT_EQ(r.semantic[0][0].item<int64_t>(), 3);
  // Pixel (1, 1): car 6, building 4, others 0 -> softmax max 0.877, below 0.9.
  EXPECT_EQ(r.semantic[1][1].item<int64_t>(), 0);
  EXPECT_EQ(r.instance[1][1].item<int64_t>(), 0);
}

TEST(PanopticFusion, PasteMaskCoversItsBoxOnly) {
  torch::Tensor m = pasteMask(torch::full({28, 28}, 2.f), {1.f, 2.f, 4.f, 3.f}, 5, 6, -7.f);
  EXPECT_EQ((m == 2.f).sum().item<int64_t>(), 3);  // row 2, columns 1-3
  EXPECT_EQ(m[2][1].item<float>(), 2.f);
  EXPECT_EQ(m[0][0].item<float>(), -7.f);
}

}  // namespace
}  // namespace lps::inference

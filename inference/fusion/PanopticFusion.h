#pragma once
// EfficientPS panoptic fusion (REFERENCE.md section 5): detections above c_t, highest first,
// are kept unless their binary mask overlaps already claimed pixels by more than o_t; each
// kept instance's fused logits FL = (sigmoid(ML_A) + sigmoid(ML_B)) * (ML_A + ML_B) compete
// with the stuff logits; stuff pixels take the semantic head's class, and become void where the
// semantic head says "thing" or the stuff segment is smaller than min_sa.

#include <torch/types.h>

#include <vector>

#include "inference/ControlParameters.h"
#include "inference/detection/InstanceHead.h"

namespace lps::inference {

struct FusedInstance {
  int learning_class = 0;
  float score = 0.f;
  int instance_id = 0;         // 1-based id in `instance`
  std::array<float, 4> box{};  // x1, y1, x2, y2 in input pixels
  int64_t pixels = 0;
};

struct PanopticFusionResult {
  torch::Tensor semantic;    // H x W int64 learning id, 0 = void
  torch::Tensor instance;    // H x W int64, 0 for stuff and void
  torch::Tensor confidence;  // H x W softmax max of the semantic head
  std::vector<FusedInstance> instances;
};

struct PanopticFusionClasses {
  std::vector<int> things;  // learning id of thing index t
  std::vector<int> stuff;   // learning ids of the stuff classes
};

// Mask logits (28 x 28) pasted into its box of an H x W image, `outside` elsewhere.
torch::Tensor pasteMask(const torch::Tensor& mask_logits, const std::array<float, 4>& box,
                        int64_t height, int64_t width, float outside);

// semantic_logits: C x H x W of one image; occupied: H x W bool (pixels with a point; areas are
// counted on them), undefined = all pixels.
PanopticFusionResult fusePanoptic(const torch::Tensor& semantic_logits,
                                  const Detections& detections,
                                  const PanopticFusionClasses& classes,
                                  const ControlParameters& controls,
                                  const torch::Tensor& occupied = {});

}  // namespace lps::inference

#pragma once
// Panoptic periphery loss (EfficientLPS, eq. L_refine): at the border pixels of every
// ground-truth instance, reward a large range step to the neighbour outside the instance.
//
//   L = -(1 / |B|) * sum_i sum_{b in B_i} max_{n in N4(b)} w_i(b, n) * (s * (r_b - r_n))^2
//
// The paper leaves open how border membership is made differentiable. LPS Studio's reading
// (REFERENCE.md section 6): B_i are the pixels of GT instance i with a 4-neighbour outside it,
// and each (b, n) pair is weighted by w_i(b, n) = p_i(b) * (1 - p_i(n)), where p_i is the
// probability of instance i from the softmax over the fused panoptic logits. The loss is lowest
// when the network puts instance i inside the border and not beyond it exactly where the range
// jumps; k_n = 1 for background neighbours is the (1 - p_i(n)) factor. Pixels without a point
// (range 0) are never neighbours. `range_scale` s keeps the term in a sane numeric range.

#include <torch/types.h>

#include "model/core/ChainedSetter.h"

namespace lps::inference {

struct PeripheryLossOptions {
  double range_scale = 1.0 / 80.0;  // ranges in units of the sensor's maximum range
  LPS_SETTER(rangeScale, range_scale)
};

// instance_probabilities: I x H x W, p_i per pixel for the I ground-truth instances (already
// aligned: channel i belongs to GT instance i); gt_instances: I x H x W bool masks;
// range: H x W metres (0 = empty pixel). Returns a scalar (0 when no instance has a border).
torch::Tensor peripheryLoss(const torch::Tensor& instance_probabilities,
                            const torch::Tensor& gt_instances, const torch::Tensor& range,
                            const PeripheryLossOptions& options = {});

}  // namespace lps::inference

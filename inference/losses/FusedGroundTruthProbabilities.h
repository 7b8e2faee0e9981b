#pragma once
// The periphery loss needs, for every ground-truth instance, its probability under the fused
// panoptic logits. During training the instance head's mask branch is run on the GT boxes
// themselves (teacher forcing), and the fusion of REFERENCE.md section 5 step 3 is applied:
// FL_i = (sigmoid(ML_A) + sigmoid(ML_B)) * (ML_A + ML_B), with ML_A the pasted mask logits and
// ML_B the semantic logits of the instance's class inside its box; a softmax over
// concat(stuff logits, FL_1..FL_G) gives p_i.

#include <torch/types.h>

#include <vector>

#include "inference/detection/InstanceHead.h"
#include "inference/losses/InstanceTargets.h"

namespace lps::inference {

// semantic_logits: C x H x W of one image at input size; pyramid: the image's levels
// (1 x C' x h x w each). Returns G x H x W probabilities (differentiable).
torch::Tensor fusedGroundTruthProbabilities(InstanceHeadImpl& head,
                                            const std::vector<torch::Tensor>& pyramid,
                                            const torch::Tensor& semantic_logits,
                                            const GroundTruthInstances& gt,
                                            const std::vector<int>& thing_classes,
                                            const std::vector<int>& stuff_classes);

}  // namespace lps::inference

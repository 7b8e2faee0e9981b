#pragma once
// Semantic head losses: weighted per-pixel log loss (optionally with OHEM, as the official
// EfficientLPS code) and Lovasz-Softmax (Berman et al., CVPR 2018).

#include <torch/types.h>

#include <vector>

#include "model/core/ChainedSetter.h"

namespace lps::inference {

struct WeightedLogLossOptions {
  int64_t ignore_index = 0;  // learning id 0 is "unlabelled" and never contributes
  // Keep only this top fraction of the hardest pixels (1.0 = all pixels; official code 0.25).
  double ohem_fraction = 1.0;
  LPS_SETTER(ignoreIndex, ignore_index)
  LPS_SETTER(ohemFraction, ohem_fraction)
};

// logits: B x C x H x W, target: B x H x W (int64 learning ids), class_weights: C (or undefined
// for uniform). Mean of weight * -log p over the kept pixels.
torch::Tensor weightedLogLoss(const torch::Tensor& logits, const torch::Tensor& target,
                              const torch::Tensor& class_weights,
                              const WeightedLogLossOptions& options = {});

// Lovasz-Softmax over the classes present in the target (ignored pixels removed).
// probabilities: B x C x H x W (softmax output), target: B x H x W.
torch::Tensor lovaszSoftmax(const torch::Tensor& probabilities, const torch::Tensor& target,
                            int64_t ignore_index = 0);

// Gradient of the Lovasz extension of the Jaccard loss for errors sorted descending.
torch::Tensor lovaszGradient(const torch::Tensor& sorted_foreground);

// Inverse-frequency weights 1 / (f_c + epsilon) from per-class pixel or point counts, as
// RangeNet++ and EfficientLPS weight their log loss; the ignored class gets 0.
std::vector<float> classWeightsFromFrequencies(const std::vector<double>& counts,
                                               int64_t ignore_index = 0, double epsilon = 1e-3);

}  // namespace lps::inference

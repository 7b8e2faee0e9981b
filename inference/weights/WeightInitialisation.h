#pragma once
// The paper's initialisation: Xavier (uniform) for every weight matrix and kernel, biases 0,
// BatchNorm weight 1 and bias 0 with fresh running statistics.

#include <torch/nn.h>

#include <cstdint>

namespace lps::inference {

void initialiseXavier(torch::nn::Module& module, uint64_t seed);

}  // namespace lps::inference

#pragma once
// Any torch module's tensors in a weights file (HDF5): every parameter and buffer as a root
// dataset named by its module path ("encoder.stem.conv.weight"), float32 (int64 for BN's
// num_batches_tracked), plus the metadata as root attributes. Loading checks every name and shape
// before touching the module.

#include <torch/nn.h>

#include <string>

#include "inference/weights/WeightsMetadata.h"
#include "model/core/Result.h"

namespace lps::inference {

// Written atomically: an existing file stays intact when anything fails.
Status saveWeights(const std::string& path, const torch::nn::Module& module,
                   const WeightsMetadata& metadata);

Result<WeightsMetadata> readWeightsMetadata(const std::string& path);

// Fills the module's parameters and buffers. The first missing, unexpected or mis-shaped
// dataset is reported by name with the expected and the found shape; the module is left
// unchanged on any error.
Status loadWeights(const std::string& path, torch::nn::Module& module);

}  // namespace lps::inference

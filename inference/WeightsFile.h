#pragma once
// Torch-free facade for EfficientLPS weights files (the HDF5 file `--model` names; layout in
// inference/README.md): write one with random weights (`lps model-init`) and describe one
// (`lps model-info`). Tensor IO is weights/ModuleWeightsHdf5.h, building the network from a file
// weights/LoadedNetwork.h; both are internal to inference/.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "inference/EfficientLpsConfig.h"
#include "inference/weights/WeightsMetadata.h"
#include "model/core/Result.h"
#include "model/schema/LabelSchema.h"

namespace lps::inference {

// Builds `config` for `schema`'s classes, initialises it (Xavier, biases 0, BN weight 1) from
// `seed` and writes it atomically to `path`.
Status createRandomWeightsFile(const EfficientLpsConfig& config, const LabelSchema& schema,
                               uint64_t seed, const std::string& path);

struct WeightsFileSummary {
  EfficientLpsConfig config;
  WeightsMetadata metadata;
  std::vector<std::pair<std::string, int64_t>> parameters_per_module;  // top-level modules
  int64_t total_parameters = 0;
  int64_t buffers = 0;  // BN statistics etc.
};

Result<WeightsFileSummary> describeWeightsFile(const std::string& path);

}  // namespace lps::inference

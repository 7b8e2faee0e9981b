#pragma once
// An EfficientLPS network built from a weights file: the architecture its metadata describes,
// with its tensors loaded; and the metadata to save with a network.

#include <string>

#include "inference/EfficientLps.h"
#include "inference/weights/ModuleWeightsHdf5.h"
#include "model/schema/LabelSchema.h"

namespace lps::inference {

struct LoadedNetwork {
  EfficientLps network{nullptr};
  EfficientLpsConfig config;
  WeightsMetadata metadata;
};

Result<LoadedNetwork> loadNetwork(const std::string& path);

// Metadata of a network made for `schema` (class names in learning-id order).
WeightsMetadata describeNetwork(const EfficientLpsConfig& config, const LabelSchema& schema,
                                const std::string& provenance);

}  // namespace lps::inference

#pragma once
// A network together with its weights file: build the architecture the file describes and load
// its tensors, or save a network with its metadata.

#include <string>

#include "inference/EfficientLps.h"
#include "inference/weights/WeightsFile.h"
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

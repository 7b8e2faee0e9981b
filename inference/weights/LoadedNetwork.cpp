#include "inference/weights/LoadedNetwork.h"

namespace lps::inference {

Result<LoadedNetwork> loadNetwork(const std::string& path) {
  auto metadata = readWeightsMetadata(path);
  if (!metadata) return metadata.error();
  auto config = EfficientLpsConfig::fromJson(metadata->architecture_json);
  if (!config) return badInput(path + ": " + config.message());
  if (static_cast<int>(metadata->class_names.size()) != config->num_classes) {
    return badInput(path + ": " + std::to_string(metadata->class_names.size()) +
                    " class names for a network with " + std::to_string(config->num_classes) +
                    " classes");
  }
  LoadedNetwork loaded;
  loaded.config = *config;
  loaded.metadata = *metadata;
  try {
    loaded.network = EfficientLps(*config);
  } catch (const c10::Error& e) {
    return badInput(path + ": cannot build the architecture (" + e.what_without_backtrace() + ")");
  }
  if (Status s = loadWeights(path, *loaded.network); !s) return s.error();
  loaded.network->eval();
  return loaded;
}

WeightsMetadata describeNetwork(const EfficientLpsConfig& config, const LabelSchema& schema,
                                const std::string& provenance) {
  WeightsMetadata m;
  m.architecture_json = config.toJson();
  m.schema_name = schema.name();
  for (int c = 0; c < schema.numLearningClasses(); ++c)
    m.class_names.push_back(schema.learningName(c));
  m.input_height = config.input_height;
  m.input_width = config.input_width;
  m.provenance = provenance;
  return m;
}

}  // namespace lps::inference

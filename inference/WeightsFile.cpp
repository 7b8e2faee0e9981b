#include "inference/WeightsFile.h"

#include "inference/weights/LoadedNetwork.h"
#include "inference/weights/WeightInitialisation.h"

namespace lps::inference {

Status createRandomWeightsFile(const EfficientLpsConfig& config, const LabelSchema& schema,
                               uint64_t seed, const std::string& path) {
  EfficientLpsConfig c = config;
  c.num_classes = schema.numLearningClasses();
  c.thing_classes = schema.thingClasses();
  if (const std::string problem = c.validate(); !problem.empty()) {
    return badInput("architecture: " + problem);
  }
  EfficientLps network(c);
  initialiseXavier(*network, seed);
  const std::string provenance =
      "random initialisation (Xavier uniform, biases 0, BN weight 1), seed " +
      std::to_string(seed) + ", preset " + c.preset;
  return saveWeights(path, *network, describeNetwork(c, schema, provenance));
}

Result<WeightsFileSummary> describeWeightsFile(const std::string& path) {
  auto loaded = loadNetwork(path);
  if (!loaded) return loaded.error();
  WeightsFileSummary s;
  s.config = loaded->config;
  s.metadata = loaded->metadata;
  for (const auto& child : loaded->network->named_children()) {
    int64_t count = 0;
    for (const auto& p : child.value()->parameters()) count += p.numel();
    s.parameters_per_module.emplace_back(child.key(), count);
    s.total_parameters += count;
  }
  for (const auto& b : loaded->network->buffers()) s.buffers += b.numel();
  return s;
}

}  // namespace lps::inference

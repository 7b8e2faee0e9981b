#pragma once
// One training example at the network's input size: the normalised input, the range for the
// proximity convolution, and the semantic (learning ids) and instance targets, made from a scan
// and its labels after optional 3D augmentation.

#include <torch/types.h>

#include <array>
#include <cstdint>

#include "inference/EfficientLpsConfig.h"
#include "model/augmentation/ScanAugmentation.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"
#include "model/schema/LabelSchema.h"

namespace lps::inference {

struct TrainingSample {
  torch::Tensor input;     // 5 x ih x iw
  torch::Tensor range;     // 1 x ih x iw
  torch::Tensor semantic;  // ih x iw int64 learning ids, 0 = ignored / empty
  torch::Tensor instance;  // ih x iw int64, 0 for stuff
};

struct SampleRecipe {
  EfficientLpsConfig config;
  std::array<float, 5> mean{};
  std::array<float, 5> stdev{};
  bool augment = true;
  ScanAugmentationOptions augmentation;
};

TrainingSample makeTrainingSample(const Scan& scan, const PanopticLabels& labels,
                                  const LabelSchema& schema, const SampleRecipe& recipe,
                                  uint64_t seed);

}  // namespace lps::inference

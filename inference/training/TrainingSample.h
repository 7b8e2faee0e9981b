#pragma once
// One training example at the network's input size: the normalised input, the range for the
// proximity convolution, and the semantic (learning ids) and instance targets, made from a scan
// and its labels after optional 3D augmentation. Remission dropout zeroes the scan's remission
// before projection, so the sample is exactly what a scan recorded without remission (an x y z
// PCD) gives at prediction: the normalisation maps the occupied pixels' 0 to -mean / std.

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
  torch::Tensor occupied;  // ih x iw bool: a point projects here (range > 0)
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
                                  uint64_t seed, bool drop_remission = false);

// The scan with every point's remission set to 0.
Scan withoutRemission(const Scan& scan);
// False when every point's remission is 0 (a format without it, like an x y z PCD).
bool hasRemission(const Scan& scan);

}  // namespace lps::inference

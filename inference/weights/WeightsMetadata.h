#pragma once
// Root attributes of an EfficientLPS weights file (see inference/README.md for the layout).

#include <array>
#include <string>
#include <vector>

namespace lps::inference {

constexpr int kWeightsFormatVersion = 1;

// Official EfficientLPS input normalisation (REFERENCE.md section 2), reordered from
// (range, x, y, z, remission) to the network's channel order (range, intensity, x, y, z).
constexpr std::array<float, 5> kInputMean = {12.12f, 0.21f, 10.88f, 0.23f, -1.04f};
constexpr std::array<float, 5> kInputStd = {12.32f, 0.16f, 11.47f, 6.91f, 0.86f};

struct WeightsMetadata {
  int format_version = kWeightsFormatVersion;
  std::string architecture_json;         // EfficientLpsConfig::toJson()
  std::string schema_name;               // e.g. "semantic-kitti"
  std::vector<std::string> class_names;  // learning ids 0..N-1
  std::array<float, 5> mean = kInputMean;
  std::array<float, 5> std = kInputStd;
  int input_height = 0;
  int input_width = 0;
  std::string provenance;  // how the weights were made (init seed, training run, conversion)
};

}  // namespace lps::inference

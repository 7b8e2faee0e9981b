#include "model/curation/PointConfidenceFile.h"

#include <cmath>
#include <cstring>

#include "model/io/AtomicFile.h"

namespace lps {

Result<std::vector<float>> readPointConfidenceFile(const std::string& path,
                                                   std::size_t expected_points) {
  auto bytes = readWholeFile(path);
  if (!bytes) return bytes.error();
  if (bytes->size() % sizeof(float) != 0) {
    return badInput(path + ": " + std::to_string(bytes->size()) +
                    " bytes is not a whole number of float32 values");
  }
  std::vector<float> values(bytes->size() / sizeof(float));
  std::memcpy(values.data(), bytes->data(), bytes->size());
  if (expected_points != 0 && values.size() != expected_points) {
    return badInput(path + ": holds " + std::to_string(values.size()) + " confidences for " +
                    std::to_string(expected_points) + " points");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]) || values[i] < 0.f || values[i] > 1.0001f) {
      return badInput(path + ": value " + std::to_string(values[i]) + " at point " +
                      std::to_string(i) + " is not a confidence in [0, 1]");
    }
  }
  return values;
}

Status writePointConfidenceFile(const std::string& path, const std::vector<float>& confidence) {
  return writeFileAtomically(path, confidence.data(), confidence.size() * sizeof(float));
}

}  // namespace lps

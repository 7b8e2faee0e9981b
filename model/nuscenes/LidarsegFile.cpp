#include "model/nuscenes/LidarsegFile.h"

#include "model/io/AtomicFile.h"

namespace lps {

Result<PanopticLabels> readLidarsegFile(const std::string& path, std::size_t expected_points) {
  auto bytes = readWholeFile(path);
  if (!bytes) return bytes.error();
  const std::size_t n = bytes->size();
  if (expected_points != 0 && n != expected_points) {
    return badInput(path + ": holds " + std::to_string(n) +
                    " lidarseg labels (one byte per point) but the scan has " +
                    std::to_string(expected_points) + " points");
  }
  PanopticLabels labels(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto index = static_cast<uint8_t>((*bytes)[i]);
    if (index >= kNuScenesGeneralClassCount) {
      return badInput(path + ": point " + std::to_string(i) + " has class index " +
                      std::to_string(index) + ", expected a nuScenes general class 0..31");
    }
    labels.set(i, index, 0);
  }
  return labels;
}

}  // namespace lps

#include "model/io/LabelFile.h"

#include <cstring>

namespace lps {

Result<PanopticLabels> readLabelFile(const std::string& path, std::size_t expected_points) {
  auto bytes = readWholeFile(path);
  if (!bytes) return bytes.error();
  if (bytes->size() % sizeof(uint32_t) != 0) {
    return badInput(path + ": size " + std::to_string(bytes->size()) +
                    " bytes is not a multiple of 4 (uint32 per point); the file is truncated");
  }
  const std::size_t n = bytes->size() / sizeof(uint32_t);
  if (expected_points != 0 && n != expected_points) {
    return badInput(path + ": holds " + std::to_string(n) + " labels but the scan has " +
                    std::to_string(expected_points) + " points");
  }
  std::vector<uint32_t> values(n);
  // An empty file has no data(): memcpy from or to a null pointer is undefined even for 0 bytes.
  if (n > 0) std::memcpy(values.data(), bytes->data(), bytes->size());
  return PanopticLabels(std::move(values));
}

Status writeLabelFile(const std::string& path, const PanopticLabels& labels,
                      const AtomicWriteOptions& options) {
  return writeFileAtomically(path, labels.values().data(), labels.size() * sizeof(uint32_t),
                             options);
}

}  // namespace lps

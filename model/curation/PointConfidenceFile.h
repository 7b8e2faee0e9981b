#pragma once
// Per-point network confidence next to a pseudo-label file: one little-endian float32 per point
// (the semantic softmax maximum at the point's pixel), in the order of the scan's .bin, like a
// .label file. `lps pseudo generate` writes one per scan (sequences/NN/confidence/FRAME.conf) so
// that curation can move the softmax threshold afterwards.

#include <cstddef>
#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps {

// `expected_points` = 0 skips the count check.
Result<std::vector<float>> readPointConfidenceFile(const std::string& path,
                                                   std::size_t expected_points = 0);

// Atomic.
Status writePointConfidenceFile(const std::string& path, const std::vector<float>& confidence);

}  // namespace lps

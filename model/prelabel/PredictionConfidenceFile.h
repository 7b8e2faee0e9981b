#pragma once
// The per-point confidence beside a network's prediction, SEQ/confidence/FRAME.bin, as `lps
// predict` and the GUI's pre-labelling write it: per point, in the order of the scan's .bin,
// float32 semantic softmax maximum then float32 share of the kNN votes its label won (8 bytes a
// point, little-endian). Not to be confused with a pseudo-label set's FRAME.conf (one float32 a
// point, model/curation/PointConfidenceFile.h), which shares the folder name.

#include <cstddef>
#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps {

constexpr std::size_t kPredictionConfidenceBytesPerPoint = 2 * sizeof(float);

// Atomic. `vote_share` of another size than `confidence` (none known) is written as 1 for
// every point.
Status writePredictionConfidenceFile(const std::string& path, const std::vector<float>& confidence,
                                     const std::vector<float>& vote_share);

}  // namespace lps

#pragma once
// SemanticKITTI .label files: one little-endian uint32 per point, same order as the .bin.

#include <cstddef>
#include <string>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/io/AtomicFile.h"

namespace lps {

// `expected_points` = 0 skips the count check.
Result<PanopticLabels> readLabelFile(const std::string& path, std::size_t expected_points = 0);

// Atomic: the previous file stays intact when anything fails.
Status writeLabelFile(const std::string& path, const PanopticLabels& labels,
                      const AtomicWriteOptions& options = {});

}  // namespace lps

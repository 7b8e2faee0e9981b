#pragma once
// Checksums of the autosave journal: CRC-32 (IEEE) per record to find a torn or damaged tail,
// FNV-1a 64 of the labels a journal was started from, to refuse replaying it on other labels.

#include <cstddef>
#include <cstdint>

#include "model/core/PanopticLabels.h"

namespace lps {

uint32_t crc32(const void* data, std::size_t bytes, uint32_t crc = 0);
uint64_t fnv1a64(const void* data, std::size_t bytes);
uint64_t labelsChecksum(const PanopticLabels& labels);

}  // namespace lps

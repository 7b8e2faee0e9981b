#pragma once
// Which scans of a dataset have an autosave journal beside their label file: edits of an earlier
// session that ended without saving (a crash, a kill), waiting to be recovered when the scan is
// opened. The window names them at start-up so that nobody forgets them.

#include <cstddef>
#include <vector>

#include "model/io/SemanticKittiDataset.h"

namespace lps {

// Indices into `entries`, ascending.
std::vector<std::size_t> scansWithJournals(const std::vector<ScanEntry>& entries);

}  // namespace lps

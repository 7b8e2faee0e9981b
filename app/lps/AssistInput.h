#pragma once
// What `lps ground` and `lps cluster` read: one scan file or a dataset, each scan with its labels
// where they exist, and where a per-scan output file goes (OUT/sequences/NN/KIND/NNNNNN.label).

#include <string>
#include <vector>

#include "model/core/Result.h"
#include "model/io/SemanticKittiDataset.h"

namespace CLI {
class App;
}

namespace lps::cli {

// SCAN (a .bin / .pcd file; labels from ../labels/NNNNNN.label beside its velodyne/ folder when
// there) or DATASET / one sequence folder, limited to `sequences` ("" = all).
Result<std::vector<ScanEntry>> listAssistScans(const std::string& input,
                                               const std::string& sequences);

// The input, --sequences and --out options both commands share; `out_help` says what --out
// writes.
void addAssistInputOptions(CLI::App* cmd, std::string& input, std::string& sequences,
                           std::string& out, const std::string& out_help);

// OUT/sequences/NN/kind/NNNNNN.label
std::string assistOutputPath(const std::string& out, const std::string& kind,
                             const ScanEntry& entry);

}  // namespace lps::cli

#pragma once
// Writing edited scans out as a SemanticKITTI dataset of their own:
// OUT/sequences/NN/velodyne/NNNNNN.bin and labels/NNNNNN.label, with the sequence's poses.txt
// and calib.txt when the source has them. Whatever the source format (KITTI .bin, PCD,
// nuScenes), the scan is converted to a KITTI .bin (x, y, z, remission; remission 0 where the
// source has none), and both files are read back and compared with what was meant to be written.
// Every file is written atomically, so a cancelled or failed export never leaves a half-written
// scan behind.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps {

struct ExportItem {
  std::string sequence;    // "00"
  std::string frame;       // "000123"
  std::string scan_path;   // the source point cloud (.bin, .pcd, .pcd.bin)
  std::string label_path;  // the saved labels to export
};

// Called after each scan; returning false stops the export (what is written stays valid).
using ExportProgress = std::function<bool(std::size_t done, std::size_t total)>;

// The scan/label pair is checked (label count = point count) before anything is written.
// Returns how many scans were written and verified (fewer than items.size() when cancelled).
Result<std::size_t> exportScans(const std::vector<ExportItem>& items, const std::string& out_root,
                                const ExportProgress& progress = {});

}  // namespace lps

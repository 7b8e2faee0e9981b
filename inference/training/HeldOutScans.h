#pragma once
// Guards the validation set against training on it: a scan is identified by its geometry, so a
// validation sweep is recognised however it is stored (the KITTI .bin of the labelled real scans
// and the x y z PCD of the same frame in the 101-scan run have the same points, in the same order).

#include <string>
#include <vector>

#include "model/core/Result.h"
#include "model/io/SemanticKittiDataset.h"

namespace lps::inference {

// SHA-256 of the points' x, y, z as float32 in file order (remission and rings left out).
Result<std::string> scanFingerprint(const ScanEntry& scan);

struct HeldOutMatch {
  std::string scan_path;      // the candidate
  std::string held_out_path;  // the validation scan it is
};

// Every candidate whose geometry equals a held-out scan's.
Result<std::vector<HeldOutMatch>> findHeldOutScans(const std::vector<ScanEntry>& candidates,
                                                   const std::vector<ScanEntry>& held_out);

// Every scan of the dataset at `root` (all sequences), labelled or not.
Result<std::vector<ScanEntry>> allScansOf(const std::string& root);

// An error naming the first match (and how many there are), ok when there is none.
Status refuseHeldOutScans(const std::vector<ScanEntry>& candidates,
                          const std::string& held_out_root, const std::string& what);

}  // namespace lps::inference

#pragma once
// Writes a curated pseudo-label set in the SemanticKITTI layout that `lps train --pseudo` reads:
// OUT/sequences/NN/velodyne/FRAME.bin (links to the source scans), labels/FRAME.label (curated,
// or the hand-edited labels), poses.txt/calib.txt links, and OUT/manifest.json with the source
// set, the thresholds, accepted and rejected instance counts per class, and the scans that were
// rejected, accepted or edited by hand. Rejected scans are left out. Every file is written
// atomically; the manifest last, so a set with a manifest is complete.

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "model/core/Result.h"
#include "model/curation/CurationSession.h"

namespace lps {

struct CuratedClassCounts {
  int64_t accepted = 0;  // instances kept (by the thresholds or by hand)
  int64_t rejected = 0;  // instances dropped (by the thresholds or by hand)
  int64_t accepted_by_hand = 0;
  int64_t rejected_by_hand = 0;
};

struct CuratedSetReport {
  std::string manifest_path;
  int64_t scans_exported = 0;
  std::vector<std::string> rejected_scans;  // "08/000001"
  std::vector<std::string> accepted_scans;
  std::vector<std::string> edited_scans;
  std::map<std::string, CuratedClassCounts> classes;  // by class name, exported scans only
  int64_t points = 0, points_labelled = 0;
};

using CurationExportProgress = std::function<void(std::size_t done, std::size_t total)>;

Result<CuratedSetReport> exportCuratedSet(const CurationSession& session, const std::string& out,
                                          const CurationExportProgress& progress = {},
                                          const std::atomic<bool>* cancel = nullptr);

}  // namespace lps

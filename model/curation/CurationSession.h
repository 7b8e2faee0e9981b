#pragma once
// One person's curation of a pseudo-label set: thresholds, accept/reject decisions per instance
// and per scan, and labels edited by hand. It holds decisions only; labels are computed from the
// set's files on demand (preview) and at export.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/curation/PseudoLabelSet.h"
#include "model/curation/ScanCuration.h"

namespace lps {

// A rejected scan is left out of the exported set; accepted and pending scans are exported.
enum class ScanDecision { kPending, kAccepted, kRejected };
const char* scanDecisionName(ScanDecision decision);

class CurationSession {
 public:
  explicit CurationSession(PseudoLabelSet set);

  const PseudoLabelSet& set() const { return set_; }
  std::size_t scanCount() const { return set_.scans().size(); }

  const CurationThresholds& thresholds() const { return thresholds_; }
  void setThresholds(const CurationThresholds& t) { thresholds_ = t; }

  InstanceDecision instanceDecision(std::size_t scan, uint32_t instance_id) const;
  void setInstanceDecision(std::size_t scan, uint32_t instance_id, InstanceDecision decision);
  // The same decision for every candidate of the scan.
  void setAllInstances(std::size_t scan, InstanceDecision decision);
  const std::map<uint32_t, InstanceDecision>& instanceDecisions(std::size_t scan) const;

  ScanDecision scanDecision(std::size_t scan) const { return scan_decisions_.at(scan); }
  void setScanDecision(std::size_t scan, ScanDecision decision);

  // Labels a person edited; exported as they are instead of the curated labels.
  void setEditedLabels(std::size_t scan, PanopticLabels labels);
  void clearEditedLabels(std::size_t scan) { edited_.erase(scan); }
  const PanopticLabels* editedLabels(std::size_t scan) const;

  // The curated labels and instance outcomes of one scan under the current thresholds.
  Result<CuratedScan> preview(std::size_t scan) const;
  // The same from inputs read before (the GUI keeps them while a slider moves).
  CuratedScan preview(std::size_t scan, const PseudoScanInputs& inputs) const;

 private:
  PseudoLabelSet set_;
  CurationThresholds thresholds_;
  std::vector<std::map<uint32_t, InstanceDecision>> instance_decisions_;
  std::vector<ScanDecision> scan_decisions_;
  std::map<std::size_t, PanopticLabels> edited_;
};

}  // namespace lps

#include "model/curation/CurationSession.h"

namespace lps {

const char* scanDecisionName(ScanDecision decision) {
  switch (decision) {
    case ScanDecision::kPending:
      return "pending";
    case ScanDecision::kAccepted:
      return "accepted";
    case ScanDecision::kRejected:
      return "rejected";
  }
  return "unknown";
}

CurationSession::CurationSession(PseudoLabelSet set)
    : set_(std::move(set)),
      thresholds_(set_.generationThresholds()),
      instance_decisions_(set_.scans().size()),
      scan_decisions_(set_.scans().size(), ScanDecision::kPending) {}

InstanceDecision CurationSession::instanceDecision(std::size_t scan, uint32_t instance_id) const {
  const auto& decisions = instance_decisions_.at(scan);
  auto it = decisions.find(instance_id);
  return it == decisions.end() ? InstanceDecision::kAuto : it->second;
}

void CurationSession::setInstanceDecision(std::size_t scan, uint32_t instance_id,
                                          InstanceDecision decision) {
  auto& decisions = instance_decisions_.at(scan);
  if (decision == InstanceDecision::kAuto) {
    decisions.erase(instance_id);
  } else {
    decisions[instance_id] = decision;
  }
}

void CurationSession::setAllInstances(std::size_t scan, InstanceDecision decision) {
  for (const PseudoCandidate& c : set_.scans().at(scan).candidates) {
    setInstanceDecision(scan, c.instance_id, decision);
  }
}

const std::map<uint32_t, InstanceDecision>& CurationSession::instanceDecisions(
    std::size_t scan) const {
  return instance_decisions_.at(scan);
}

void CurationSession::setScanDecision(std::size_t scan, ScanDecision decision) {
  scan_decisions_.at(scan) = decision;
}

void CurationSession::setEditedLabels(std::size_t scan, PanopticLabels labels) {
  if (scan < scanCount()) edited_[scan] = std::move(labels);
}

const PanopticLabels* CurationSession::editedLabels(std::size_t scan) const {
  auto it = edited_.find(scan);
  return it == edited_.end() ? nullptr : &it->second;
}

Result<CuratedScan> CurationSession::preview(std::size_t scan) const {
  auto inputs = set_.loadInputs(scan);
  if (!inputs) return inputs.error();
  return preview(scan, *inputs);
}

CuratedScan CurationSession::preview(std::size_t scan, const PseudoScanInputs& inputs) const {
  ScanCurationInput in;
  in.network = &inputs.network;
  in.confidence = &inputs.confidence;
  in.candidates = &set_.scans().at(scan).candidates;
  in.decisions = &instance_decisions_.at(scan);
  return curateScan(in, thresholds_);
}

}  // namespace lps

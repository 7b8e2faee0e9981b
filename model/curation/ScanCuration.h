#pragma once
// The curation rule for one scan, applied to the network's labels before any regularisation:
// 1. every labelled point whose confidence is below the softmax threshold becomes unlabelled
//    (skipped when the scan has no per-point confidence);
// 2. each candidate instance is then kept or dropped as a whole: rejected by hand -> dropped;
//    accepted by hand -> kept (a person checked it; step 1 still applies to its points);
//    otherwise kept when its score reaches the score threshold and it keeps at least P_limit
//    points. A dropped instance's points become unlabelled ("unlabelled" beats a wrong class).
// Points of instances that are not in the candidate table, and stuff, only see step 1.

#include <cstdint>
#include <map>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/curation/CandidateTable.h"

namespace lps {

// Defaults keep what `lps pseudo generate` kept with its defaults (P_limit 50, no softmax cut).
struct CurationThresholds {
  double min_score = 0.0;
  std::size_t p_limit = 50;
  double softmax_threshold = 0.0;
  LPS_SETTER(minScore, min_score)
  LPS_SETTER(pLimit, p_limit)
  LPS_SETTER(softmaxThreshold, softmax_threshold)
  bool operator==(const CurationThresholds& o) const {
    return min_score == o.min_score && p_limit == o.p_limit &&
           softmax_threshold == o.softmax_threshold;
  }
};

enum class InstanceDecision { kAuto, kAccept, kReject };

enum class InstanceOutcome { kKept, kAccepted, kRejected, kBelowScore, kBelowPLimit };
const char* instanceOutcomeName(InstanceOutcome outcome);
inline bool isKept(InstanceOutcome o) {
  return o == InstanceOutcome::kKept || o == InstanceOutcome::kAccepted;
}

struct CuratedInstance {
  PseudoCandidate candidate;
  int64_t points = 0;          // points left after the softmax threshold
  double mean_confidence = 0;  // over those points; 0 without confidence
  InstanceDecision decision = InstanceDecision::kAuto;
  InstanceOutcome outcome = InstanceOutcome::kKept;
};

struct CuratedScan {
  PanopticLabels labels;
  std::vector<CuratedInstance> instances;  // candidate table order
  int64_t points_below_softmax = 0;
  int64_t points_in_dropped_instances = 0;
  int64_t points_labelled = 0;
};

struct ScanCurationInput {
  const PanopticLabels* network = nullptr;                   // the network's labels, one per point
  const std::vector<float>* confidence = nullptr;            // null or empty: no softmax step
  const std::vector<PseudoCandidate>* candidates = nullptr;  // this scan's rows
  const std::map<uint32_t, InstanceDecision>* decisions = nullptr;  // by instance id; may be null
};

CuratedScan curateScan(const ScanCurationInput& input, const CurationThresholds& thresholds);

}  // namespace lps

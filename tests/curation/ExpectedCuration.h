#pragma once
// The expected curated labels of a hand-made scan, worked out instance by instance from the
// point ranges the set was built from (not from the label files).

#include <map>

#include "model/curation/ScanCuration.h"
#include "tests/curation/HandMadePseudoSet.h"

namespace lps::test {

inline PanopticLabels expectedCuratedLabels(int scan, const CurationThresholds& t,
                                            const std::map<uint32_t, InstanceDecision>& d = {}) {
  const std::vector<float> conf = handMadeConfidence(scan);
  PanopticLabels labels(kHandMadePoints, 0u);
  for (std::size_t i = 170; i < 270; ++i) {
    if (conf[i] >= t.softmax_threshold) labels.set(i, 40u, 0u);
  }
  for (const HandMadeInstance& inst : handMadeInstances(scan)) {
    std::vector<std::size_t> survivors;
    for (std::size_t i = inst.first; i < inst.first + inst.count; ++i) {
      if (conf[i] >= t.softmax_threshold) survivors.push_back(i);
    }
    const auto it = d.find(inst.id);
    const InstanceDecision decision = it == d.end() ? InstanceDecision::kAuto : it->second;
    const bool keep = decision == InstanceDecision::kAccept ||
                      (decision == InstanceDecision::kAuto && inst.score >= t.min_score &&
                       survivors.size() >= t.p_limit);
    if (!keep) continue;
    for (std::size_t i : survivors) labels.set(i, inst.raw_class, inst.id);
  }
  return labels;
}

}  // namespace lps::test

#include "model/curation/ScanCuration.h"

namespace lps {

const char* instanceOutcomeName(InstanceOutcome outcome) {
  switch (outcome) {
    case InstanceOutcome::kKept:
      return "kept";
    case InstanceOutcome::kAccepted:
      return "accepted";
    case InstanceOutcome::kRejected:
      return "rejected";
    case InstanceOutcome::kBelowScore:
      return "below_score";
    case InstanceOutcome::kBelowPLimit:
      return "below_p_limit";
  }
  return "unknown";
}

CuratedScan curateScan(const ScanCurationInput& in, const CurationThresholds& t) {
  CuratedScan out;
  out.labels = *in.network;
  const std::size_t n = out.labels.size();
  const bool with_confidence = in.confidence && in.confidence->size() == n && n > 0;
  if (with_confidence) {
    for (std::size_t i = 0; i < n; ++i) {
      if (out.labels.raw(i) != 0 && (*in.confidence)[i] < t.softmax_threshold) {
        out.labels.set(i, 0u);
        ++out.points_below_softmax;
      }
    }
  }

  std::map<uint32_t, std::size_t> index_of_id;
  for (const PseudoCandidate& c : *in.candidates) {
    index_of_id[c.instance_id] = out.instances.size();
    CuratedInstance ci;
    ci.candidate = c;
    if (in.decisions) {
      auto d = in.decisions->find(c.instance_id);
      if (d != in.decisions->end()) ci.decision = d->second;
    }
    out.instances.push_back(ci);
  }
  // A point belongs to a candidate when it carries its id and class, as in the generator.
  std::vector<int> owner(n, -1);
  std::vector<double> confidence_sum(out.instances.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const uint32_t id = out.labels.instance(i);
    if (id == 0) continue;
    auto it = index_of_id.find(id);
    if (it == index_of_id.end()) continue;
    CuratedInstance& ci = out.instances[it->second];
    if (out.labels.semantic(i) != ci.candidate.raw_class) continue;
    owner[i] = static_cast<int>(it->second);
    ++ci.points;
    if (with_confidence) confidence_sum[it->second] += (*in.confidence)[i];
  }
  for (std::size_t k = 0; k < out.instances.size(); ++k) {
    CuratedInstance& ci = out.instances[k];
    if (with_confidence && ci.points > 0)
      ci.mean_confidence = confidence_sum[k] / static_cast<double>(ci.points);
    if (ci.decision == InstanceDecision::kReject) {
      ci.outcome = InstanceOutcome::kRejected;
    } else if (ci.decision == InstanceDecision::kAccept) {
      ci.outcome = InstanceOutcome::kAccepted;
    } else if (ci.candidate.score < t.min_score) {
      ci.outcome = InstanceOutcome::kBelowScore;
    } else if (ci.points < static_cast<int64_t>(t.p_limit)) {
      ci.outcome = InstanceOutcome::kBelowPLimit;
    } else {
      ci.outcome = InstanceOutcome::kKept;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (owner[i] >= 0 && !isKept(out.instances[owner[i]].outcome)) {
      out.labels.set(i, 0u);
      ++out.points_in_dropped_instances;
    }
    out.points_labelled += out.labels.raw(i) != 0;
  }
  return out;
}

}  // namespace lps

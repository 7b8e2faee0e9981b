#include "model/annotation/InstanceIds.h"

#include <algorithm>
#include <map>
#include <utility>

#include "model/annotation/MovingClasses.h"

namespace lps {

bool isInstanceMember(uint32_t label, const InstanceRef& instance) {
  return PanopticLabels::instanceOf(label) == instance.id && instance.id != 0 &&
         instanceSpaceOf(PanopticLabels::semanticOf(label)) == instanceSpaceOf(instance.semantic);
}

std::vector<uint32_t> instanceMembers(const PanopticLabels& labels, const InstanceRef& instance) {
  std::vector<uint32_t> out;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (isInstanceMember(labels.raw(i), instance)) out.push_back(static_cast<uint32_t>(i));
  }
  return out;
}

std::vector<uint32_t> freeInstanceIds(const PanopticLabels& labels, uint32_t /*semantic*/,
                                      std::size_t count) {
  // Unused by every class of the scan: SemanticKITTI tools (and `lps check`'s
  // instance_multiple_classes) read one id on two classes as one object with two classes.
  std::vector<bool> used(kMaxInstanceId + 1, false);
  used[0] = true;
  uint32_t largest = 0;
  for (uint32_t value : labels.values()) {
    const uint32_t id = PanopticLabels::instanceOf(value);
    used[id] = true;
    if (id > largest) largest = id;
  }
  std::vector<uint32_t> ids;
  for (uint32_t id = largest + 1; id <= kMaxInstanceId && ids.size() < count; ++id)
    ids.push_back(id);
  for (uint32_t id = 1; id < largest && ids.size() < count; ++id) {
    if (!used[id]) ids.push_back(id);
  }
  if (ids.size() < count) ids.clear();
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::optional<uint32_t> freeInstanceId(const PanopticLabels& labels, uint32_t semantic) {
  const auto ids = freeInstanceIds(labels, semantic, 1);
  if (ids.empty()) return std::nullopt;
  return ids.front();
}

std::vector<InstanceSummary> listInstances(const PanopticLabels& labels,
                                           const std::vector<Provenance>& provenance) {
  struct Tally {
    std::map<uint32_t, uint32_t> per_class;  // so that the summary can name the majority class
    uint32_t manual = 0;
    std::array<uint32_t, kProvenanceCount> provenance{};
  };
  std::map<std::pair<uint32_t, uint32_t>, Tally> tallies;  // (space, id)
  const bool with_provenance = provenance.size() == labels.size();
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const uint32_t id = labels.instance(i);
    if (id == 0) continue;
    const uint32_t semantic = labels.semantic(i);
    Tally& t = tallies[{instanceSpaceOf(semantic), id}];
    ++t.per_class[semantic];
    if (with_provenance) {
      if (provenance[i] == Provenance::kManual) ++t.manual;
      ++t.provenance[static_cast<int>(provenance[i])];
    }
  }
  std::vector<InstanceSummary> out;
  out.reserve(tallies.size());
  for (const auto& [key, tally] : tallies) {
    InstanceSummary s;
    s.ref.id = key.second;
    s.manual_count = tally.manual;
    s.provenance_counts = tally.provenance;
    uint32_t best = 0;
    for (const auto& [semantic, n] : tally.per_class) {
      s.point_count += n;
      if (n > best) {
        best = n;
        s.ref.semantic = semantic;
      }
    }
    out.push_back(s);
  }
  return out;
}

std::string provenanceSummary(const InstanceSummary& summary) {
  int sources = 0, source = 0;
  for (int k = 1; k < kProvenanceCount; ++k) {  // unlabelled points do not make an instance mixed
    if (summary.provenance_counts[k] > 0) ++sources, source = k;
  }
  if (sources == 0) return std::string();
  return sources == 1 ? provenanceName(static_cast<Provenance>(source)) : "mixed";
}

}  // namespace lps

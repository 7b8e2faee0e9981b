#pragma once
// Instances of a scan: an instance is the points sharing one instance id within one id space
// (a static thing class together with its moving variant, see MovingClasses.h). SemanticKITTI
// instance ids are per scan; a fresh id is unused by every class of the scan, so that no id
// ever names instances of two classes.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/annotation/Provenance.h"
#include "model/core/PanopticLabels.h"

namespace lps {

constexpr uint32_t kMaxInstanceId = 0xFFFFu;

struct InstanceRef {
  uint32_t semantic = 0;  // any raw id of the instance's space (10 and 252 name the same space)
  uint32_t id = 0;        // > 0
  bool operator==(const InstanceRef& o) const { return semantic == o.semantic && id == o.id; }
};

bool isInstanceMember(uint32_t label, const InstanceRef& instance);
// Point indices of the instance, ascending.
std::vector<uint32_t> instanceMembers(const PanopticLabels& labels, const InstanceRef& instance);

// `count` ids no point of the scan uses (whatever its class; `semantic` is the class the ids are
// for), preferring ids above the largest in use, then
// gaps below it; ascending; empty when fewer than `count` of the 65535 ids are free.
std::vector<uint32_t> freeInstanceIds(const PanopticLabels& labels, uint32_t semantic,
                                      std::size_t count);
std::optional<uint32_t> freeInstanceId(const PanopticLabels& labels, uint32_t semantic);

struct InstanceSummary {
  InstanceRef ref;  // ref.semantic: the raw class most of its points have
  uint32_t point_count = 0;
  uint32_t manual_count = 0;  // points an annotator labelled (0 without provenance)
  // Points per Provenance value (all 0 without provenance).
  std::array<uint32_t, kProvenanceCount> provenance_counts{};
};
// "ground truth", "predicted", "pseudo", "manual" when all labelled points of the instance share
// that provenance, "mixed" otherwise; empty without provenance.
std::string provenanceSummary(const InstanceSummary& summary);
// Every instance of the scan, ordered by space, then id, for the instance panel.
std::vector<InstanceSummary> listInstances(const PanopticLabels& labels,
                                           const std::vector<Provenance>& provenance = {});

}  // namespace lps

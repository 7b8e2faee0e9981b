#pragma once
// Instances of a scan: an instance is the points sharing one instance id within one id space
// (a static thing class together with its moving variant, see MovingClasses.h). SemanticKITTI
// instance ids are per scan, so a fresh id only has to be unused in that space in this scan.

#include <cstdint>
#include <optional>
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

// `count` ids unused in the semantic's id space, preferring ids above the largest in use, then
// gaps below it; ascending; empty when fewer than `count` of the 65535 ids are free.
std::vector<uint32_t> freeInstanceIds(const PanopticLabels& labels, uint32_t semantic,
                                      std::size_t count);
std::optional<uint32_t> freeInstanceId(const PanopticLabels& labels, uint32_t semantic);

struct InstanceSummary {
  InstanceRef ref;  // ref.semantic: the raw class most of its points have
  uint32_t point_count = 0;
  uint32_t manual_count = 0;  // points an annotator labelled (0 without provenance)
};
// Every instance of the scan, ordered by space, then id, for the instance panel.
std::vector<InstanceSummary> listInstances(const PanopticLabels& labels,
                                           const std::vector<Provenance>& provenance = {});

}  // namespace lps

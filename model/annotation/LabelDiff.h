#pragma once
// What one edit changed: the changed points only, sorted by index, with label and provenance
// before and after. Undo steps and journal records store these instead of label copies.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/annotation/Provenance.h"
#include "model/core/PanopticLabels.h"

namespace lps {

struct PointLabelChange {
  uint32_t point = 0;
  uint32_t before = 0;
  uint32_t after = 0;
  Provenance provenance_before = Provenance::kUnlabelled;
  Provenance provenance_after = Provenance::kUnlabelled;

  bool changesNothing() const { return before == after && provenance_before == provenance_after; }
  bool operator==(const PointLabelChange& o) const {
    return point == o.point && before == o.before && after == o.after &&
           provenance_before == o.provenance_before && provenance_after == o.provenance_after;
  }
};

class LabelDiff {
 public:
  LabelDiff() = default;
  // Changes must come in strictly increasing point order; no-op changes are dropped here.
  void add(const PointLabelChange& change);

  bool empty() const { return changes_.empty(); }
  std::size_t size() const { return changes_.size(); }
  const std::vector<PointLabelChange>& changes() const { return changes_; }
  std::vector<uint32_t> points() const;
  std::size_t memoryBytes() const { return changes_.capacity() * sizeof(PointLabelChange); }

  void applyForward(PanopticLabels& labels, std::vector<Provenance>& provenance) const;
  void applyBackward(PanopticLabels& labels, std::vector<Provenance>& provenance) const;
  // Whether the labels hold this diff's before (or after) values, checked before a journal
  // replay. Provenance is left out: .label files do not store it, so a reopened scan may differ.
  bool matchesBefore(const PanopticLabels& labels) const;
  bool matchesAfter(const PanopticLabels& labels) const;

  // This diff followed by `later`, as one diff (a brush stroke's samples); points that end where
  // they started drop out.
  void append(const LabelDiff& later);
  LabelDiff inverted() const;

  bool operator==(const LabelDiff& o) const { return changes_ == o.changes_; }
  bool operator!=(const LabelDiff& o) const { return !(*this == o); }

 private:
  std::vector<PointLabelChange> changes_;
};

}  // namespace lps

#include "model/annotation/LabelDiff.h"

#include <stdexcept>

namespace lps {

void LabelDiff::add(const PointLabelChange& change) {
  if (!changes_.empty() && change.point <= changes_.back().point) {
    // A programming error, not user input: diffs are built from sorted, unique point sets.
    throw std::logic_error("LabelDiff::add: points must be strictly increasing");
  }
  if (!change.changesNothing()) changes_.push_back(change);
}

std::vector<uint32_t> LabelDiff::points() const {
  std::vector<uint32_t> out;
  out.reserve(changes_.size());
  for (const auto& c : changes_) out.push_back(c.point);
  return out;
}

void LabelDiff::applyForward(PanopticLabels& labels, std::vector<Provenance>& provenance) const {
  for (const auto& c : changes_) {
    labels.set(c.point, c.after);
    provenance[c.point] = c.provenance_after;
  }
}

void LabelDiff::applyBackward(PanopticLabels& labels, std::vector<Provenance>& provenance) const {
  for (const auto& c : changes_) {
    labels.set(c.point, c.before);
    provenance[c.point] = c.provenance_before;
  }
}

bool LabelDiff::matchesBefore(const PanopticLabels& labels) const {
  for (const auto& c : changes_) {
    if (c.point >= labels.size() || labels.raw(c.point) != c.before) return false;
  }
  return true;
}

bool LabelDiff::matchesAfter(const PanopticLabels& labels) const {
  for (const auto& c : changes_) {
    if (c.point >= labels.size() || labels.raw(c.point) != c.after) return false;
  }
  return true;
}

void LabelDiff::append(const LabelDiff& later) {
  // Merge of two sorted lists: a point in both keeps the earlier "before" and the later "after".
  std::vector<PointLabelChange> merged;
  merged.reserve(changes_.size() + later.changes_.size());
  auto a = changes_.begin();
  auto b = later.changes_.begin();
  while (a != changes_.end() || b != later.changes_.end()) {
    PointLabelChange next;
    if (b == later.changes_.end() || (a != changes_.end() && a->point < b->point)) {
      next = *a++;
    } else if (a == changes_.end() || b->point < a->point) {
      next = *b++;
    } else {
      next = *a++;
      next.after = b->after;
      next.provenance_after = b->provenance_after;
      ++b;
    }
    if (!next.changesNothing()) merged.push_back(next);
  }
  changes_ = std::move(merged);
}

LabelDiff LabelDiff::inverted() const {
  LabelDiff out;
  out.changes_.reserve(changes_.size());
  for (const auto& c : changes_) {
    out.changes_.push_back({c.point, c.after, c.before, c.provenance_after, c.provenance_before});
  }
  return out;
}

}  // namespace lps

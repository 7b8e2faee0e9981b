#include "model/annotation/UndoHistory.h"

#include <utility>

namespace lps {

void UndoHistory::record(std::string name, LabelDiff diff, bool merge) {
  if (clean_position_ && *clean_position_ > position_) clean_position_.reset();
  steps_.resize(position_);
  if (merge && position_ > 0) {
    // The state after the merged step changes, so it can no longer be the saved one.
    if (clean_position_ == position_) clean_position_.reset();
    steps_.back().diff.append(diff);
    return;
  }
  steps_.push_back(EditStep{std::move(name), std::move(diff)});
  position_ = steps_.size();
}

std::size_t UndoHistory::memoryBytes() const {
  std::size_t bytes = steps_.capacity() * sizeof(EditStep);
  for (const auto& s : steps_) bytes += s.diff.memoryBytes() + s.name.capacity();
  return bytes;
}

}  // namespace lps

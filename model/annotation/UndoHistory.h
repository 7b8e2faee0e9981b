#pragma once
// The undo/redo stack of one scan's edits. Unbounded: steps hold compact diffs, so a day of
// edits stays in the megabytes. Knows which position equals the saved file (the clean state).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "model/annotation/LabelDiff.h"

namespace lps {

struct EditStep {
  std::string name;  // for the menu: "Undo assign car"
  LabelDiff diff;
};

class UndoHistory {
 public:
  // Drops the redo tail. With `merge`, folds the diff into the step just done (a brush stroke
  // is one step however many samples it has).
  void record(std::string name, LabelDiff diff, bool merge);

  bool canUndo() const { return position_ > 0; }
  bool canRedo() const { return position_ < steps_.size(); }
  const EditStep& stepToUndo() const { return steps_[position_ - 1]; }
  const EditStep& stepToRedo() const { return steps_[position_]; }
  void moveBack() { --position_; }
  void moveForward() { ++position_; }

  std::size_t size() const { return steps_.size(); }
  std::size_t position() const { return position_; }
  std::size_t memoryBytes() const;

  void markClean() { clean_position_ = position_; }
  // False once the saved state can no longer be reached by undo/redo.
  bool isClean() const { return clean_position_ == position_; }
  // The position that equals the saved file; empty once it can no longer be reached.
  std::optional<std::size_t> cleanPosition() const { return clean_position_; }

 private:
  std::vector<EditStep> steps_;
  std::size_t position_ = 0;  // steps_[0, position_) are done
  std::optional<std::size_t> clean_position_ = 0;
};

}  // namespace lps

#pragma once
// "Next scan to do" and "next scan to review": the first scan after the current one (wrapping
// around, the current one last) whose review state asks for that work.

#include <cstddef>
#include <optional>
#include <vector>

#include "model/workflow/ReviewState.h"

namespace lps {

enum class ReviewWork {
  kToDo,      // todo, in_progress or rejected: an annotator's work
  kToReview,  // in_review: the reviewer's work
};

bool needsWork(ReviewState state, ReviewWork work);

// `states[i]` is scan i's state; `current` may be states.size() (no scan open: search from 0).
std::optional<std::size_t> nextScanNeeding(const std::vector<ReviewState>& states,
                                           std::size_t current, ReviewWork work);

}  // namespace lps

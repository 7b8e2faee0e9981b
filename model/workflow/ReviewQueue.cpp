#include "model/workflow/ReviewQueue.h"

namespace lps {

bool needsWork(ReviewState state, ReviewWork work) {
  if (work == ReviewWork::kToReview) return state == ReviewState::kInReview;
  return state == ReviewState::kToDo || state == ReviewState::kInProgress ||
         state == ReviewState::kRejected;
}

std::optional<std::size_t> nextScanNeeding(const std::vector<ReviewState>& states,
                                           std::size_t current, ReviewWork work) {
  const std::size_t n = states.size();
  if (n == 0) return std::nullopt;
  const std::size_t start = current < n ? current + 1 : 0;
  for (std::size_t step = 0; step < n; ++step) {
    const std::size_t i = (start + step) % n;
    if (needsWork(states[i], work)) return i;
  }
  return std::nullopt;
}

}  // namespace lps

#include "model/workflow/ReviewState.h"

namespace lps {

const char* reviewStateName(ReviewState state) {
  switch (state) {
    case ReviewState::kToDo:
      return "todo";
    case ReviewState::kInProgress:
      return "in_progress";
    case ReviewState::kLabelled:
      return "labelled";
    case ReviewState::kInReview:
      return "in_review";
    case ReviewState::kApproved:
      return "approved";
    case ReviewState::kRejected:
      return "rejected";
  }
  return "todo";
}

const char* reviewStateLabel(ReviewState state) {
  switch (state) {
    case ReviewState::kToDo:
      return "to do";
    case ReviewState::kInProgress:
      return "in progress";
    case ReviewState::kLabelled:
      return "labelled";
    case ReviewState::kInReview:
      return "in review";
    case ReviewState::kApproved:
      return "approved";
    case ReviewState::kRejected:
      return "rejected";
  }
  return "to do";
}

std::vector<ReviewState> allReviewStates() {
  return {ReviewState::kToDo,     ReviewState::kInProgress, ReviewState::kLabelled,
          ReviewState::kInReview, ReviewState::kApproved,   ReviewState::kRejected};
}

std::optional<ReviewState> reviewStateFromName(const std::string& name) {
  for (ReviewState s : allReviewStates()) {
    if (name == reviewStateName(s)) return s;
  }
  return std::nullopt;
}

const char* projectRoleName(ProjectRole role) {
  return role == ProjectRole::kReviewer ? "reviewer" : "annotator";
}

std::optional<ProjectRole> projectRoleFromName(const std::string& name) {
  if (name == "annotator") return ProjectRole::kAnnotator;
  if (name == "reviewer") return ProjectRole::kReviewer;
  return std::nullopt;
}

Status checkTransition(ProjectRole role, ReviewState from, ReviewState to) {
  if (role == ProjectRole::kReviewer) return Status::ok();
  if (to == ReviewState::kApproved || to == ReviewState::kRejected) {
    return badInput(std::string("only a reviewer may set ") + reviewStateName(to) +
                    " (use the reviewer role)");
  }
  if (from == ReviewState::kApproved) {
    return badInput("the scan is approved: only a reviewer may change its state");
  }
  return Status::ok();
}

}  // namespace lps

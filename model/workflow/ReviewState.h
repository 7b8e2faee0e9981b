#pragma once
// The review state of a scan in the project database, and who may set which state.
//
//   to do -> in progress -> labelled -> in review -> approved
//                                                 \-> rejected -> in progress ...
// Annotators set the four working states; reviewers set every state, and only they approve or
// reject. An approved scan is frozen for annotators: only a reviewer moves it again.

#include <optional>
#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps {

enum class ReviewState { kToDo, kInProgress, kLabelled, kInReview, kApproved, kRejected };
enum class ProjectRole { kAnnotator, kReviewer };

// The database / JSON / CLI name: "todo", "in_progress", "labelled", "in_review", "approved",
// "rejected".
const char* reviewStateName(ReviewState state);
// The name shown to a person ("to do", "in progress", ...).
const char* reviewStateLabel(ReviewState state);
std::optional<ReviewState> reviewStateFromName(const std::string& name);
std::vector<ReviewState> allReviewStates();

const char* projectRoleName(ProjectRole role);
std::optional<ProjectRole> projectRoleFromName(const std::string& name);

// Ok when `role` may move a scan from `from` to `to`, otherwise a message that says who may.
Status checkTransition(ProjectRole role, ReviewState from, ReviewState to);

}  // namespace lps

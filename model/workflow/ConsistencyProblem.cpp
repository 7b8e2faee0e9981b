#include "model/workflow/ConsistencyProblem.h"

#include <array>

namespace lps {
namespace {

constexpr std::array<const char*, kProblemKindCount> kNames = {
    "thing_without_instance", "stuff_with_instance",  "instance_multiple_classes",
    "instance_split",         "small_instance",       "isolated_points",
    "unlabelled_share",       "point_count_mismatch", "unknown_label",
    "instance_class_change",  "class_flicker"};

}  // namespace

const char* problemKindName(ProblemKind kind) { return kNames[static_cast<std::size_t>(kind)]; }

std::optional<ProblemKind> problemKindFromName(const std::string& name) {
  for (std::size_t k = 0; k < kNames.size(); ++k) {
    if (name == kNames[k]) return static_cast<ProblemKind>(k);
  }
  return std::nullopt;
}

std::vector<ProblemKind> allProblemKinds() {
  std::vector<ProblemKind> kinds;
  for (int k = 0; k < kProblemKindCount; ++k) kinds.push_back(static_cast<ProblemKind>(k));
  return kinds;
}

}  // namespace lps

#pragma once
// One finding of the consistency checks (`lps check`, the Problems dock): what is wrong, in which
// scan, on which points, and the instance and class it concerns.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lps {

enum class ProblemKind {
  kThingWithoutInstance,     // thing-class points with instance id 0
  kStuffWithInstance,        // stuff-class (or unlabelled) points with an instance id
  kInstanceMultipleClasses,  // one thing instance id over several raw classes
  kInstanceSplit,            // an instance in pieces farther apart than the split distance
  kSmallInstance,            // an instance with fewer points than the minimum
  kIsolatedPoints,           // labelled points whose neighbours all carry another label
  kUnlabelledShare,          // more unlabelled points than the allowed share
  kPointCountMismatch,       // the label file holds another number of points than the scan
  kUnknownLabel,             // raw ids the schema does not know
  kInstanceClassChange,      // an instance id whose class changes between scans of a sequence
  kClassFlicker,             // static points whose class flips between registered scans
};

constexpr int kProblemKindCount = 11;

// The JSON name ("thing_without_instance", ...).
const char* problemKindName(ProblemKind kind);
std::optional<ProblemKind> problemKindFromName(const std::string& name);
std::vector<ProblemKind> allProblemKinds();

struct ConsistencyProblem {
  ProblemKind kind = ProblemKind::kThingWithoutInstance;
  std::string scan;                        // "NN/NNNNNN"; empty for a scan checked on its own
  std::vector<uint32_t> points;            // the offending point indices, ascending
  uint32_t instance = 0;                   // 0 when the problem is not about one instance
  std::optional<uint32_t> semantic;        // raw class the problem is about
  std::optional<uint32_t> other_semantic;  // the class it conflicts with (previous scan, ...)
  double share = 0.0;                      // kUnlabelledShare: unlabelled points / points
  std::string detail;                      // one sentence for a person

  bool operator==(const ConsistencyProblem& o) const {
    return kind == o.kind && scan == o.scan && points == o.points && instance == o.instance &&
           semantic == o.semantic && other_semantic == o.other_semantic;
  }
};

}  // namespace lps

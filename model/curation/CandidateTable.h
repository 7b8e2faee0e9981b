#pragma once
// The candidate table `lps pseudo generate` writes per sequence (sequences/NN/candidates.csv):
// one row per predicted instance with its class, detection score, points kept and mean
// confidence. Columns are found by their header names, so added columns do not break reading.

#include <cstdint>
#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps {

struct PseudoCandidate {
  std::string frame;  // "000000"
  uint32_t instance_id = 0;
  std::string class_name;
  uint32_t raw_class = 0;
  int learning_class = 0;
  double score = 0;
  int64_t points = 0;  // points the generator kept (after its softmax threshold)
  double mean_confidence = 0;
  std::string status;  // "kept", "below_p_limit", "below_softmax"
};

Result<std::vector<PseudoCandidate>> parseCandidateTable(const std::string& text,
                                                         const std::string& source_name);
Result<std::vector<PseudoCandidate>> readCandidateTable(const std::string& path);

}  // namespace lps

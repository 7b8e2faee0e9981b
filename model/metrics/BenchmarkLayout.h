#pragma once
// The SemanticKITTI benchmark's folder layout for evaluation: ground truth in
// DATASET/sequences/NN/labels/*.label, predictions in PREDICTIONS/sequences/NN/predictions/*.label.
// Files are paired by name; a missing or extra prediction file is an error, never skipped.

#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps {

struct EvaluationPair {
  std::string sequence;   // "08"
  std::string frame;      // "000000"
  std::string gt_path;    // DATASET/sequences/08/labels/000000.label
  std::string pred_path;  // PREDICTIONS/sequences/08/predictions/000000.label
};

// `sequences` empty: every sequence of DATASET/sequences that has a labels/ folder.
// Pairs come in sequence, then frame order.
Result<std::vector<EvaluationPair>> pairBenchmarkFiles(const std::string& dataset,
                                                       const std::string& predictions,
                                                       const std::vector<std::string>& sequences);

}  // namespace lps

#pragma once
// The regularisation of pseudo labels (REFERENCE.md section 7): prefer "unlabelled" to a wrong
// class. First every point whose semantic softmax max is below the softmax threshold becomes 0;
// then every instance left with fewer than P_limit points becomes 0 as a whole. Each predicted
// instance stays in the candidate table with the reason it was kept or dropped.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "inference/Predictor.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"

namespace lps::inference {

enum class CandidateStatus { kKept, kBelowPLimit, kBelowSoftmax };
const char* candidateStatusName(CandidateStatus status);

// One predicted instance after regularisation; figures over the points it keeps (before the
// P_limit decision), so a dropped candidate shows why.
struct PseudoLabelCandidate {
  uint32_t instance_id = 0;
  uint32_t raw_class = 0;
  int learning_class = 0;
  float score = 0.f;
  std::size_t points = 0;
  double mean_confidence = 0;
  std::array<int, 4> box_2d{-1, -1, -1, -1};  // row_min, col_min, row_max, col_max
  std::array<float, 3> box_min{}, box_max{};
  CandidateStatus status = CandidateStatus::kKept;
};

struct PseudoLabelCounts {
  int64_t scans = 0;
  int64_t points = 0;
  int64_t points_labelled = 0;               // non-zero in the written labels
  int64_t points_unlabelled_by_network = 0;  // already 0 in the prediction
  int64_t points_below_softmax = 0;
  int64_t points_in_small_instances = 0;  // dropped with their instance (P_limit)
  int64_t points_off_their_ground = 0;    // dropped by the ground check (GroundConsistency.h)
  int64_t instances_kept = 0;
  int64_t instances_below_p_limit = 0;
  int64_t instances_below_softmax = 0;  // every point below the softmax threshold
  void add(const PseudoLabelCounts& o);
};

struct RegularisedLabels {
  PanopticLabels labels;
  std::vector<PseudoLabelCandidate> candidates;
  PseudoLabelCounts counts;
};

struct RegularisationInput {
  const Scan* scan = nullptr;
  const PanopticLabels* labels = nullptr;          // predicted, one per point
  const std::vector<float>* confidence = nullptr;  // softmax max at each point's pixel
  const std::vector<PredictedInstance>* instances = nullptr;
  const std::vector<int32_t>* pixel_of_point = nullptr;  // -1 = not projected
  int image_width = 1;
};

RegularisedLabels regularisePseudoLabels(const RegularisationInput& input, double softmax_threshold,
                                         std::size_t p_limit);

}  // namespace lps::inference

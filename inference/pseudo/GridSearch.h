#pragma once
// Choosing the pseudo-label generator's setting (REFERENCE.md section 7): every grid point is
// scored on the labelled validation scans by TP and FP counted as in PQ matching, summed over
// all evaluated classes; the best maximises (TP - FP) / TP among the points whose PQ reaches
// the cutoff.

#include <functional>
#include <vector>

#include "inference/ControlParameters.h"
#include "model/core/Result.h"
#include "model/metrics/PanopticCounts.h"
#include "model/schema/LabelSchema.h"

namespace lps::inference {

struct GridPointScore {
  ControlParameters controls;
  int64_t tp = 0, fp = 0, fn = 0;  // segments, summed over the evaluated classes
  double pq = 0;                   // mean PQ over the evaluated classes
  double objective = 0;            // (TP - FP) / TP; -infinity when TP is 0
  bool meets_cutoff = false;       // pq >= cutoff
  double seconds = 0;              // time spent on this point (post-processing, detection)
};

// (TP - FP) / TP, or -infinity without true positives (no setting to prefer).
double pseudoLabelObjective(int64_t tp, int64_t fp);

GridPointScore scoreGridPoint(const ControlParameters& controls, const PanopticCounts& counts,
                              const LabelSchema& schema, double pq_cutoff);

// Index of the best point, -1 when none reaches the cutoff with a true positive. Ties go to
// the higher PQ, then to the earlier point.
int bestGridPoint(const std::vector<GridPointScore>& scores);

// The search with the counting injected: `counts_of` gives the accumulated panoptic tallies of
// one setting over the validation scans.
using CountsOfSetting = std::function<Result<PanopticCounts>(const ControlParameters&)>;
Result<std::vector<GridPointScore>> searchGrid(const std::vector<ControlParameters>& points,
                                               const CountsOfSetting& counts_of,
                                               const LabelSchema& schema, double pq_cutoff);

}  // namespace lps::inference

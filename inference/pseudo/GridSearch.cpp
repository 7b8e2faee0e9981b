#include "inference/pseudo/GridSearch.h"

#include <limits>

#include "model/metrics/PanopticScores.h"

namespace lps::inference {

double pseudoLabelObjective(int64_t tp, int64_t fp) {
  if (tp <= 0) return -std::numeric_limits<double>::infinity();
  return static_cast<double>(tp - fp) / static_cast<double>(tp);
}

GridPointScore scoreGridPoint(const ControlParameters& controls, const PanopticCounts& counts,
                              const LabelSchema& schema, double pq_cutoff) {
  GridPointScore s;
  s.controls = controls;
  for (int c : schema.evaluatedClasses()) {
    s.tp += counts.tp[c];
    s.fp += counts.fp[c];
    s.fn += counts.fn[c];
  }
  s.pq = panopticScores(counts, schema).pq;
  s.objective = pseudoLabelObjective(s.tp, s.fp);
  s.meets_cutoff = s.pq >= pq_cutoff;
  return s;
}

int bestGridPoint(const std::vector<GridPointScore>& scores) {
  int best = -1;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const GridPointScore& s = scores[i];
    if (!s.meets_cutoff || s.tp <= 0) continue;
    if (best < 0 || s.objective > scores[best].objective ||
        (s.objective == scores[best].objective && s.pq > scores[best].pq)) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

Result<std::vector<GridPointScore>> searchGrid(const std::vector<ControlParameters>& points,
                                               const CountsOfSetting& counts_of,
                                               const LabelSchema& schema, double pq_cutoff) {
  std::vector<GridPointScore> out;
  out.reserve(points.size());
  for (const ControlParameters& p : points) {
    auto counts = counts_of(p);
    if (!counts) return counts.error();
    out.push_back(scoreGridPoint(p, *counts, schema, pq_cutoff));
  }
  return out;
}

}  // namespace lps::inference

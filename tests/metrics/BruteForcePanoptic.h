#pragma once
// A deliberately naive second implementation of the benchmark's panoptic tallies, straight from
// REFERENCE.md section 8: one pass per class, std::map everywhere, plain double sums. The tests
// compare PanopticEvaluator against it.

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/schema/LabelSchema.h"

namespace lps::test {

struct BruteForceClass {
  int64_t tp = 0, fp = 0, fn = 0;
  double iou_sum = 0.0;
  int64_t sem_tp = 0, sem_fp = 0, sem_fn = 0;
};

inline std::vector<BruteForceClass> bruteForcePanoptic(const LabelSchema& schema,
                                                       const std::vector<PanopticLabels>& gts,
                                                       const std::vector<PanopticLabels>& preds,
                                                       int min_points) {
  const int n = schema.numLearningClasses();
  std::vector<BruteForceClass> out(n);
  auto learning = [&](uint32_t label) {
    const int c = schema.toLearning(label & 0xFFFFu);
    return c < 0 ? 0 : c;
  };
  for (std::size_t s = 0; s < gts.size(); ++s) {
    const auto& g = gts[s].values();
    const auto& p = preds[s].values();
    for (int cl : schema.evaluatedClasses()) {
      std::map<uint32_t, int64_t> gt_area, pred_area;
      std::map<std::pair<uint32_t, uint32_t>, int64_t> overlap;
      for (std::size_t i = 0; i < g.size(); ++i) {
        const int gc = learning(g[i]);
        if (schema.isIgnored(gc)) continue;
        const int pc = learning(p[i]);
        if (gc == cl && pc == cl) ++out[cl].sem_tp;
        if (gc != cl && pc == cl) ++out[cl].sem_fp;
        if (gc == cl && pc != cl) ++out[cl].sem_fn;
        // A segment is one whole raw label, as the script's segment id.
        if (gc == cl) ++gt_area[g[i]];
        if (pc == cl) ++pred_area[p[i]];
        if (gc == cl && pc == cl) ++overlap[{g[i], p[i]}];
      }
      std::map<uint32_t, bool> gt_matched, pred_matched;
      for (const auto& [ids, inter] : overlap) {
        const double iou = static_cast<double>(inter) /
                           static_cast<double>(gt_area[ids.first] + pred_area[ids.second] - inter);
        if (iou > 0.5) {
          ++out[cl].tp;
          out[cl].iou_sum += iou;
          gt_matched[ids.first] = true;
          pred_matched[ids.second] = true;
        }
      }
      for (const auto& [id, area] : gt_area) {
        if (!gt_matched[id] && area >= min_points) ++out[cl].fn;
      }
      for (const auto& [id, area] : pred_area) {
        if (!pred_matched[id] && area >= min_points) ++out[cl].fp;
      }
    }
  }
  return out;
}

// PQ of one brute-force class, with the reference's formulas.
inline double bruteForcePq(const BruteForceClass& c) {
  if (c.tp == 0) return 0.0;
  return (c.iou_sum / c.tp) * (c.tp / (c.tp + 0.5 * c.fp + 0.5 * c.fn));
}
inline double bruteForceIou(const BruteForceClass& c) {
  const int64_t u = c.sem_tp + c.sem_fp + c.sem_fn;
  return u == 0 ? 0.0 : static_cast<double>(c.sem_tp) / static_cast<double>(u);
}

}  // namespace lps::test

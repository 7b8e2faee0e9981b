#include "model/metrics/ScanScores.h"

#include <algorithm>
#include <numeric>

#include "model/metrics/PanopticScores.h"

namespace lps {
namespace {

// Mean of the values, 1 when there are none.
double meanOrOne(const std::vector<double>& values) {
  if (values.empty()) return 1.0;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

}  // namespace

ScanScore scoreScan(const PanopticCounts& scan, const LabelSchema& schema) {
  ScanScore out;
  std::vector<double> pq, pq_things, pq_stuff, iou;
  for (int c : schema.evaluatedClasses()) {
    const ClassScores s = classScores(scan, schema, c);
    if (s.present) iou.push_back(s.iou);
    if (s.tp + s.fp + s.fn == 0) continue;
    pq.push_back(s.pq);
    (s.thing ? pq_things : pq_stuff).push_back(s.pq);
    if (out.worst_class < 0 || s.pq < out.worst_class_pq) {
      out.worst_class = c;
      out.worst_class_name = s.name;
      out.worst_class_pq = s.pq;
    }
  }
  out.pq = meanOrOne(pq);
  out.miou = meanOrOne(iou);
  out.pq_things = meanOrOne(pq_things);
  out.pq_stuff = meanOrOne(pq_stuff);
  return out;
}

std::vector<std::size_t> rankWorstFirst(const std::vector<ScanScore>& scores) {
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (scores[a].pq != scores[b].pq) return scores[a].pq < scores[b].pq;
    return scores[a].miou < scores[b].miou;
  });
  return order;
}

}  // namespace lps

#include "model/metrics/PanopticCounts.h"

#include <string>

namespace lps {

PanopticCounts::PanopticCounts(int classes)
    : num_classes(classes),
      confusion(static_cast<std::size_t>(classes) * classes, 0),
      tp(classes, 0),
      fp(classes, 0),
      fn(classes, 0) {}

int64_t PanopticCounts::semanticFp(int c) const {
  int64_t row = 0;
  for (int g = 0; g < num_classes; ++g) row += confusionAt(c, g);
  return row - semanticTp(c);
}

int64_t PanopticCounts::semanticFn(int c) const {
  int64_t column = 0;
  for (int p = 0; p < num_classes; ++p) column += confusionAt(p, c);
  return column - semanticTp(c);
}

double PanopticCounts::tpIouSum(int c) const {
  double sum = 0.0;
  for (const auto& [position, sums] : scan_iou_sums) {
    if (c >= 0 && static_cast<std::size_t>(c) < sums.size()) sum += sums[c];
  }
  return sum;
}

Status PanopticCounts::merge(const PanopticCounts& other) {
  if (other.num_classes != num_classes) {
    return badInput("cannot merge panoptic tallies of " + std::to_string(other.num_classes) +
                    " classes into tallies of " + std::to_string(num_classes));
  }
  bool disjoint = true;
  for (const auto& entry : other.scan_iou_sums)
    disjoint = disjoint && !scan_iou_sums.count(entry.first);
  for (std::size_t i = 0; i < confusion.size(); ++i) confusion[i] += other.confusion[i];
  for (int c = 0; c < num_classes; ++c) {
    tp[c] += other.tp[c];
    fp[c] += other.fp[c];
    fn[c] += other.fn[c];
  }
  if (disjoint) {
    scan_iou_sums.insert(other.scan_iou_sums.begin(), other.scan_iou_sums.end());
  } else {
    // Positions counted independently (e.g. every countScan result is at 0): other's scans
    // follow ours, in their order.
    int64_t next = scan_iou_sums.empty() ? 0 : scan_iou_sums.rbegin()->first + 1;
    for (const auto& entry : other.scan_iou_sums) scan_iou_sums[next++] = entry.second;
  }
  for (const auto& [id, n] : other.unknown_gt_ids) unknown_gt_ids[id] += n;
  for (const auto& [id, n] : other.unknown_pred_ids) unknown_pred_ids[id] += n;
  scans += other.scans;
  points += other.points;
  evaluated_points += other.evaluated_points;
  return Status::ok();
}

PanopticCounts PanopticCounts::atScanPosition(int64_t scan_position) const {
  PanopticCounts moved = *this;
  moved.scan_iou_sums.clear();
  std::vector<double> sums(num_classes, 0.0);
  for (const auto& [position, scan_sums] : scan_iou_sums) {
    for (std::size_t c = 0; c < sums.size() && c < scan_sums.size(); ++c) sums[c] += scan_sums[c];
  }
  moved.scan_iou_sums[scan_position] = sums;
  return moved;
}

}  // namespace lps

#pragma once
// The tallies panoptic evaluation accumulates over scans: per learning class TP/FP/FN and TP IoU
// sums, the semantic confusion matrix, and raw ids the schema does not know.
//
// The benchmark script adds each scan's IoU sum to a running double, scan after scan, so its
// SQ depends on the order of those additions in the last bit. To give the script's numbers and
// still merge tallies from threads or processes exactly, the IoU sums are kept per scan, keyed
// by the scan's position in the evaluation order, and added up in that order when the figures
// are computed. Everything else is an integer count.

#include <cstdint>
#include <map>
#include <vector>

#include "model/core/Result.h"

namespace lps {

struct PanopticCounts {
  int num_classes = 0;
  // confusion[pred * num_classes + gt], points whose GT class is ignored left out (the reference
  // zeroes those columns). Rows of ignored predicted classes stay: they are FNs of the GT class.
  std::vector<int64_t> confusion;
  std::vector<int64_t> tp, fp, fn;
  // Scan position -> per class sum of that scan's TP IoUs (summed as numpy sums them).
  std::map<int64_t, std::vector<double>> scan_iou_sums;
  // Raw semantic id -> points, for ids the schema's learning_map lacks (evaluated as class 0,
  // as the benchmark's zero-filled lookup table does).
  std::map<uint32_t, int64_t> unknown_gt_ids;
  std::map<uint32_t, int64_t> unknown_pred_ids;
  int64_t scans = 0;
  int64_t points = 0;            // all points seen
  int64_t evaluated_points = 0;  // points whose GT class is not ignored

  PanopticCounts() = default;
  explicit PanopticCounts(int classes);

  int64_t confusionAt(int pred, int gt) const {
    return confusion[static_cast<std::size_t>(pred) * num_classes + gt];
  }
  // Semantic TP/FP/FN of a class from the confusion matrix, as the reference's getSemIoUStats.
  int64_t semanticTp(int c) const { return confusionAt(c, c); }
  int64_t semanticFp(int c) const;
  int64_t semanticFn(int c) const;
  // Sum of the TP IoUs of class c over all scans, added in scan order as the script does.
  double tpIouSum(int c) const;

  // Adds `other`; fails when the class counts differ. When the two hold distinct scan positions
  // they keep them (parallel parts of one evaluation); otherwise other's scans are appended
  // after ours, so merging countScan results one by one follows the order of the calls.
  Status merge(const PanopticCounts& other);
  // The same tallies with the scan IoU sums moved to position `scan_position` (for tallies of
  // one scan, counted where the position was not known).
  PanopticCounts atScanPosition(int64_t scan_position) const;
};

}  // namespace lps

#pragma once
// Panoptic quality of predicted labels against ground truth, exactly as the SemanticKITTI
// benchmark computes it (semantic-kitti-api evaluate_panoptic.py with auxiliary/eval_np.py):
// - raw semantic ids of GT and prediction go through the schema's learning_map; raw ids it does
//   not know become class 0, as the script's zero-filled lookup table makes them;
// - points whose GT class is ignored are removed before anything else;
// - per evaluated class, a segment is one full raw label (semantic and instance bits, the script's
//   segment id), in GT and in the prediction separately: road (40) and lane-marking (60) are two
//   road segments, car (10) and moving-car (252) with one instance id two car segments; stuff
//   with instance 0 is one segment per raw class, a thing with instance 0 too;
// - a GT/predicted segment pair of the same class with IoU > 0.5 is a TP (its IoU is summed);
//   unmatched segments with at least min_points points are FN (GT) or FP (prediction), for
//   stuff classes too; TPs need no minimum size.
// Tallies accumulate over scans (addScan) and merge exactly across evaluators: give each scan
// its position in the evaluation order, and any split of the scans over threads or processes
// yields the same figures, bit for bit, as the script's single pass.

#include <cstddef>
#include <cstdint>

#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/metrics/PanopticCounts.h"
#include "model/metrics/PanopticScores.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct PanopticEvaluatorOptions {
  // Smallest unmatched segment counted as FP or FN: 50 for SemanticKITTI (the benchmark's
  // --min_inst_points default), 15 for nuScenes.
  int min_points = 50;
  LPS_SETTER(minPoints, min_points)
};

class PanopticEvaluator {
 public:
  explicit PanopticEvaluator(LabelSchema schema, PanopticEvaluatorOptions options = {});

  // The tallies of one scan alone (at scan position 0); fails when the label counts differ.
  Result<PanopticCounts> countScan(const PanopticLabels& gt, const PanopticLabels& pred) const;
  // Counts one scan and adds it after the last scan position held.
  Status addScan(const PanopticLabels& gt, const PanopticLabels& pred);
  // Counts one scan and adds it at `scan_position` (its index in the whole evaluation).
  Status addScan(const PanopticLabels& gt, const PanopticLabels& pred, int64_t scan_position);
  // Adds the tallies of one scan from countScan at `scan_position`.
  Status addScanCounts(const PanopticCounts& scan, int64_t scan_position);
  // Adds tallies counted elsewhere (another thread or process) with the same schema (see
  // PanopticCounts::merge for the scan positions).
  Status merge(const PanopticCounts& counts) { return counts_.merge(counts); }
  Status merge(const PanopticEvaluator& other) { return merge(other.counts()); }
  void reset() { counts_ = PanopticCounts(schema_.numLearningClasses()); }

  const PanopticCounts& counts() const { return counts_; }
  PanopticScores results() const { return panopticScores(counts_, schema_); }
  const LabelSchema& schema() const { return schema_; }
  const PanopticEvaluatorOptions& options() const { return options_; }

 private:
  LabelSchema schema_;
  PanopticEvaluatorOptions options_;
  PanopticCounts counts_;
};

}  // namespace lps

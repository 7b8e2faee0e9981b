#pragma once
// A failure review: ground truth plus one prediction folder and optionally a baseline folder,
// both in the benchmark layout that `lps eval` reads (PREDICTIONS/sequences/NN/predictions/).
// Every figure comes from evaluateDataset (model/metrics/DatasetEvaluation.h), the evaluation
// `lps eval` runs, so the review and the command line agree to the bit.
// Per-point error maps are read on demand, one scan at a time.

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/Result.h"
#include "model/metrics/BenchmarkLayout.h"
#include "model/metrics/BorderIoU.h"
#include "model/metrics/PanopticEvaluator.h"
#include "model/metrics/ScanScores.h"
#include "model/review/PointErrorMap.h"
#include "model/review/ReviewConfusion.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct ReviewOptions {
  std::string dataset;                 // DATASET with sequences/NN/labels/
  std::string predictions;             // PREDICTIONS with sequences/NN/predictions/
  std::string baseline;                // a second PREDICTIONS folder; empty = none
  std::vector<std::string> sequences;  // empty = every sequence with labels/
  int min_points = PanopticEvaluatorOptions().min_points;
  bool border_iou = true;  // needs DATASET/sequences/NN/velodyne/FRAME.bin for every scan
  LPS_SETTER(datasetPath, dataset)
  LPS_SETTER(predictionsPath, predictions)
  LPS_SETTER(baselinePath, baseline)
  LPS_SETTER(onlySequences, sequences)
  LPS_SETTER(minPoints, min_points)
  LPS_SETTER(borderIoU, border_iou)
};

struct ReviewedScan {
  EvaluationPair pair;        // GT and prediction paths
  std::string baseline_path;  // empty without a baseline
  std::string scan_path;      // DATASET/sequences/NN/velodyne/FRAME.bin
  ScanScore score;
  std::optional<ScanScore> baseline_score;
  ConfusionMatrix confusion;  // the prediction's, of this scan alone
};

// What one model scored over the whole review.
struct ReviewedModel {
  PanopticScores scores;
  std::optional<BorderIoUScores> border;  // absent when border IoU was off or scans are missing
};

using ReviewProgress = std::function<void(std::size_t done, std::size_t total)>;

class ReviewSession {
 public:
  // Reads and scores every scan. `cancel` (may be null) stops it early with an error.
  static Result<ReviewSession> open(const ReviewOptions& options, const LabelSchema& schema,
                                    const ReviewProgress& progress = {},
                                    const std::atomic<bool>* cancel = nullptr);

  const ReviewOptions& options() const { return options_; }
  const LabelSchema& schema() const { return schema_; }
  const std::vector<ReviewedScan>& scans() const { return scans_; }
  const ReviewedModel& prediction() const { return prediction_; }
  const ReviewedModel* baseline() const { return baseline_ ? &*baseline_ : nullptr; }
  bool hasBaseline() const { return baseline_.has_value(); }

  // Index of the scan, or -1.
  int find(const std::string& sequence, const std::string& frame) const;
  // Scan indices, lowest PQ first (ties by mIoU), as `lps eval --per-scan` orders them.
  std::vector<std::size_t> worstFirst() const;
  // Per-point error classes of one scan (the labels are read again).
  Result<PointErrorMap> errorMap(std::size_t index) const;
  // The prediction's confusion matrix over every scan of the review (the sum of the scans').
  const ConfusionMatrix& confusion() const { return confusion_; }
  // The points of scan `index` in confusion cell (row, column) (the labels are read again).
  Result<std::vector<int32_t>> confusionCellPoints(std::size_t index, int row, int column) const;

 private:
  ReviewSession(ReviewOptions options, LabelSchema schema)
      : options_(std::move(options)), schema_(std::move(schema)) {}

  ReviewOptions options_;
  LabelSchema schema_;
  std::vector<ReviewedScan> scans_;
  ReviewedModel prediction_;
  std::optional<ReviewedModel> baseline_;
  ConfusionMatrix confusion_;
};

}  // namespace lps

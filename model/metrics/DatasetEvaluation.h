#pragma once
// The evaluation of a benchmark folder pair (BenchmarkLayout.h), scan by scan: each scan's
// ground truth and prediction are read, counted (PanopticEvaluator::countScan), scored
// (scoreScan) and added to the tallies at its index, optionally with border IoU. Workers keep
// tallies of their own that merge exactly at the end, so the number of threads never changes a
// figure. `lps eval` (per shard) and the failure review (per model) both evaluate with it.

#include <atomic>
#include <cstddef>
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
#include "model/schema/LabelSchema.h"

namespace lps {

// Called with each scan's counts (its index into the pairs) from the worker that counted it.
using ScanCountsObserver = std::function<void(std::size_t index, const PanopticCounts& counts)>;

struct DatasetEvaluationOptions {
  int min_points = PanopticEvaluatorOptions().min_points;
  int threads = 1;
  // Border IoU reads DATASET/sequences/NN/velodyne/FRAME.bin of every scan (velodynePathOf).
  bool border_iou = false;
  std::string dataset;
  ScanCountsObserver on_scan_counts;  // may be empty (e.g. the review's per-scan confusion)
  LPS_SETTER(minPoints, min_points)
  LPS_SETTER(threadCount, threads)
  DatasetEvaluationOptions& borderIoU(bool on, std::string dataset_folder) {
    border_iou = on;
    dataset = std::move(dataset_folder);
    return *this;
  }
};

struct DatasetEvaluation {
  PanopticCounts counts;                  // every evaluated scan added at its index into the pairs
  std::vector<ScanScore> scan_scores;     // one per pair; default for pairs not evaluated
  std::optional<BorderIoUScores> border;  // with border_iou only
};

// Called after each scan, from the worker that evaluated it (any thread).
using EvaluationProgress = std::function<void(std::size_t done, std::size_t total)>;

// DATASET/sequences/NN/velodyne/FRAME.bin of the pair's scan.
std::string velodynePathOf(const std::string& dataset, const EvaluationPair& pair);

// Evaluates the pairs at `positions` (indices into `pairs`, e.g. one shard's). The first error
// in pair order is returned (the workers stop at the first one); `cancel` (may be null) stops
// the evaluation with an error.
Result<DatasetEvaluation> evaluateDatasetScans(const std::vector<EvaluationPair>& pairs,
                                               const std::vector<std::size_t>& positions,
                                               const LabelSchema& schema,
                                               const DatasetEvaluationOptions& options,
                                               const EvaluationProgress& progress = {},
                                               const std::atomic<bool>* cancel = nullptr);
// Every pair.
Result<DatasetEvaluation> evaluateDataset(const std::vector<EvaluationPair>& pairs,
                                          const LabelSchema& schema,
                                          const DatasetEvaluationOptions& options,
                                          const EvaluationProgress& progress = {},
                                          const std::atomic<bool>* cancel = nullptr);

}  // namespace lps

#pragma once
// `lps pseudo search`: the grid search on labelled validation scans. Scans are the outer loop,
// so only one scan's network outputs are held at a time; the backbone runs once per scan and
// detection once per scan and set of instance-head parameters.

#include <string>
#include <vector>

#include "inference/pseudo/ControlGrid.h"
#include "inference/pseudo/GridSearch.h"
#include "model/backprojection/KnnBackProjector.h"
#include "model/core/Result.h"
#include "model/schema/LabelSchema.h"

namespace lps::inference {

struct PseudoSearchOptions {
  std::string model;
  std::string dataset;
  std::vector<std::string> sequences;  // empty = all
  double pq_cutoff = 0.5;
  int threads = 1;
  std::size_t max_scans = 0;  // 0 = every labelled scan of the sequences
  int min_points = 50;        // the evaluator's FP/FN segment size (SemanticKITTI 50)
  KnnBackProjectionOptions knn;
};

struct PseudoSearchReport {
  std::vector<GridPointScore> points;
  int best = -1;  // index into points, -1 when no point reaches the cutoff
  std::size_t scans = 0;
  int detection_runs = 0;      // instance-head passes over all scans
  double network_seconds = 0;  // backbone, semantic head and detection
  double post_processing_seconds = 0;
  double total_seconds = 0;
  double secondsPerGridPoint() const {
    return points.empty() ? 0.0 : total_seconds / static_cast<double>(points.size());
  }
};

Result<PseudoSearchReport> runPseudoSearch(const PseudoSearchOptions& options,
                                           const ControlGrid& grid, const LabelSchema& schema);

// The report as CSV: one row per grid point (every control parameter, TP, FP, FN, PQ,
// objective, whether it meets the cutoff, whether it is the best, seconds).
std::string gridSearchCsv(const PseudoSearchReport& report);

}  // namespace lps::inference

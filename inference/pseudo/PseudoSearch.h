#pragma once
// `lps pseudo search`: the grid search on labelled validation scans. Scans are the outer loop,
// so only one scan's network outputs are held at a time; the backbone runs once per scan and
// detection once per scan and set of instance-head parameters.
//
// Batch use: searchShard evaluates the scans of one shard (or MPI rank) for every setting and
// keeps each scan's tallies at its position in the whole list; the shards' tallies merge
// exactly (PseudoSearchTallies.h), so scoring the merged tallies gives the settings' scores and
// the best setting of one process, bit for bit.

#include <string>
#include <vector>

#include "inference/pseudo/ControlGrid.h"
#include "inference/pseudo/GridSearch.h"
#include "model/backprojection/KnnBackProjector.h"
#include "model/core/Result.h"
#include "model/jobs/ShardSpec.h"
#include "model/metrics/PanopticCounts.h"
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
  ShardSpec shard;  // the scans of the list this process evaluates
};

// What one shard of the search accumulated: per grid point, the panoptic tallies of its scans
// (at their positions in the whole list) and the seconds spent on the point.
struct PseudoSearchTallies {
  std::string schema_name;
  int min_points = 0;
  int64_t search_scans = 0;  // scans of the whole search, over all shards
  std::string grid_key;      // the grid's settings, hashed: shards of other grids do not merge
  std::vector<PanopticCounts> counts;
  std::vector<double> seconds;
  int64_t detection_runs = 0;
  double network_seconds = 0;
  double post_processing_seconds = 0;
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

// The hash of a grid's settings, in order (exact: hexadecimal floats).
std::string controlGridKey(const std::vector<ControlParameters>& points);

// The tallies of options.shard's scans for every point of the grid.
Result<PseudoSearchTallies> searchShard(const PseudoSearchOptions& options, const ControlGrid& grid,
                                        const LabelSchema& schema);

// Scores of every point and the best one, from tallies of the whole search (or of a shard:
// then scores of its scans only). `total_seconds` is the wall time to report.
PseudoSearchReport scorePseudoSearch(const ControlGrid& grid, const PseudoSearchTallies& tallies,
                                     const LabelSchema& schema, double pq_cutoff,
                                     double total_seconds);

// searchShard then scorePseudoSearch.
Result<PseudoSearchReport> runPseudoSearch(const PseudoSearchOptions& options,
                                           const ControlGrid& grid, const LabelSchema& schema);

// The report as CSV: one row per grid point (every control parameter, TP, FP, FN, PQ,
// objective, whether it meets the cutoff, whether it is the best, seconds).
std::string gridSearchCsv(const PseudoSearchReport& report);

}  // namespace lps::inference

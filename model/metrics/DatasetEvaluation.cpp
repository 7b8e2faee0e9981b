#include "model/metrics/DatasetEvaluation.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <numeric>
#include <thread>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"

namespace lps {
namespace {

// What the workers share; each scan's score and error land at its index.
struct EvaluationRun {
  const std::vector<EvaluationPair>& pairs;
  const std::vector<std::size_t>& positions;
  const LabelSchema& schema;
  const DatasetEvaluationOptions& options;
  const EvaluationProgress& progress;
  const std::atomic<bool>* cancel;
  std::vector<ScanScore> scan_scores;
  std::vector<std::string> errors;  // per pair, empty when fine
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> failed{false};
};

// Evaluates one scan; returns an error message or "".
std::string evaluateScan(EvaluationRun& run, std::size_t index, PanopticEvaluator& panoptic,
                         BorderIoUEvaluator& border) {
  const EvaluationPair& pair = run.pairs[index];
  auto gt = readLabelFile(pair.gt_path);
  if (!gt) return gt.message();
  auto pred = readLabelFile(pair.pred_path);
  if (!pred) return pred.message();
  if (pred->size() != gt->size()) {
    return pair.pred_path + ": holds " + std::to_string(pred->size()) + " labels but " +
           pair.gt_path + " holds " + std::to_string(gt->size());
  }
  auto counts = panoptic.countScan(*gt, *pred);
  if (!counts) return pair.pred_path + ": " + counts.message();
  run.scan_scores[index] = scoreScan(*counts, run.schema);
  if (run.options.on_scan_counts) run.options.on_scan_counts(index, *counts);
  const Status added = panoptic.addScanCounts(*counts, static_cast<int64_t>(index));
  if (!added) return added.message();
  if (run.options.border_iou) {
    auto scan = readPointCloud(velodynePathOf(run.options.dataset, pair));
    if (!scan) return scan.message() + " (needed for border IoU)";
    if (scan->size() != gt->size()) {
      return scan->source_path + ": " + std::to_string(scan->size()) + " points but " +
             pair.gt_path + " holds " + std::to_string(gt->size()) + " labels";
    }
    const ProjectedScan projected = projectScan(*scan, ProjectionConfig());
    const Status border_added = border.addScan(projected.image, *gt, *pred);
    if (!border_added) return pair.pred_path + ": " + border_added.message();
  }
  return "";
}

void worker(EvaluationRun& run, PanopticEvaluator& panoptic, BorderIoUEvaluator& border) {
  while (!run.failed) {
    if (run.cancel && *run.cancel) {
      run.failed = true;
      return;
    }
    const std::size_t k = run.next++;
    if (k >= run.positions.size()) return;
    const std::size_t i = run.positions[k];
    run.errors[i] = evaluateScan(run, i, panoptic, border);
    if (!run.errors[i].empty()) {
      run.failed = true;
      return;
    }
    const std::size_t done = ++run.done;
    if (run.progress) run.progress(done, run.positions.size());
  }
}

}  // namespace

std::string velodynePathOf(const std::string& dataset, const EvaluationPair& pair) {
  return (std::filesystem::path(dataset) / "sequences" / pair.sequence / "velodyne" /
          (pair.frame + ".bin"))
      .string();
}

Result<DatasetEvaluation> evaluateDatasetScans(const std::vector<EvaluationPair>& pairs,
                                               const std::vector<std::size_t>& positions,
                                               const LabelSchema& schema,
                                               const DatasetEvaluationOptions& options,
                                               const EvaluationProgress& progress,
                                               const std::atomic<bool>* cancel) {
  if (options.min_points < 1) return badInput("min_points must be at least 1");
  for (std::size_t i : positions) {
    if (i >= pairs.size()) return internalError("scan position past the evaluation pairs");
  }
  EvaluationRun run{pairs,
                    positions,
                    schema,
                    options,
                    progress,
                    cancel,
                    std::vector<ScanScore>(pairs.size()),
                    std::vector<std::string>(pairs.size())};
  const PanopticEvaluatorOptions eval_options =
      PanopticEvaluatorOptions().minPoints(options.min_points);
  const int threads =
      std::max(1, std::min<int>(options.threads, static_cast<int>(positions.size())));
  std::vector<std::unique_ptr<PanopticEvaluator>> panoptic;
  std::vector<std::unique_ptr<BorderIoUEvaluator>> border;
  for (int t = 0; t < threads; ++t) {
    panoptic.push_back(std::make_unique<PanopticEvaluator>(schema, eval_options));
    border.push_back(std::make_unique<BorderIoUEvaluator>(schema));
  }
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    pool.emplace_back(worker, std::ref(run), std::ref(*panoptic[t]), std::ref(*border[t]));
  }
  worker(run, *panoptic[0], *border[0]);
  for (auto& th : pool) th.join();
  for (const std::string& e : run.errors) {
    if (!e.empty()) return badInput(e);
  }
  if (cancel && *cancel) return badInput("evaluation cancelled");
  for (int t = 1; t < threads; ++t) {
    const Status merged = panoptic[0]->merge(*panoptic[t]);
    if (!merged) return internalError(merged.message());
    border[0]->merge(*border[t]);
  }
  DatasetEvaluation result;
  result.counts = panoptic[0]->counts();
  result.scan_scores = std::move(run.scan_scores);
  if (options.border_iou) result.border = border[0]->results();
  return result;
}

Result<DatasetEvaluation> evaluateDataset(const std::vector<EvaluationPair>& pairs,
                                          const LabelSchema& schema,
                                          const DatasetEvaluationOptions& options,
                                          const EvaluationProgress& progress,
                                          const std::atomic<bool>* cancel) {
  std::vector<std::size_t> all(pairs.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return evaluateDatasetScans(pairs, all, schema, options, progress, cancel);
}

}  // namespace lps

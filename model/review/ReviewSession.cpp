#include "model/review/ReviewSession.h"

#include <filesystem>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

// Tallies of one model, filled scan by scan in review order.
struct ModelTally {
  PanopticEvaluator panoptic;
  BorderIoUEvaluator border;
  ModelTally(const LabelSchema& schema, int min_points)
      : panoptic(schema, PanopticEvaluatorOptions().minPoints(min_points)), border(schema) {}
};

// `confusion` (may be null) receives the scan's confusion matrix.
Result<ScanScore> addScan(ModelTally& tally, const LabelSchema& schema, std::size_t index,
                          const PanopticLabels& gt, const std::string& pred_path,
                          const RangeImage* image, ConfusionMatrix* confusion = nullptr) {
  auto pred = readLabelFile(pred_path);
  if (!pred) return pred.error();
  if (pred->size() != gt.size()) {
    return badInput(pred_path + ": holds " + std::to_string(pred->size()) +
                    " labels but the ground truth holds " + std::to_string(gt.size()));
  }
  auto counts = tally.panoptic.countScan(gt, *pred);
  if (!counts) return badInput(pred_path + ": " + counts.message());
  if (confusion) *confusion = confusionFromCounts(*counts, schema);
  const Status added = tally.panoptic.addScanCounts(*counts, static_cast<int64_t>(index));
  if (!added) return added.error();
  if (image) {
    const Status border_added = tally.border.addScan(*image, gt, *pred);
    if (!border_added) return badInput(pred_path + ": " + border_added.message());
  }
  return scoreScan(*counts, schema);
}

ReviewedModel finish(const ModelTally& tally, bool with_border) {
  ReviewedModel model;
  model.scores = tally.panoptic.results();
  if (with_border) model.border = tally.border.results();
  return model;
}

}  // namespace

Result<ReviewSession> ReviewSession::open(const ReviewOptions& options, const LabelSchema& schema,
                                          const ReviewProgress& progress,
                                          const std::atomic<bool>* cancel) {
  if (options.min_points < 1) return badInput("review: min_points must be at least 1");
  auto pairs = pairBenchmarkFiles(options.dataset, options.predictions, options.sequences);
  if (!pairs) return pairs.error();
  std::vector<EvaluationPair> baseline_pairs;
  const bool with_baseline = !options.baseline.empty();
  if (with_baseline) {
    auto b = pairBenchmarkFiles(options.dataset, options.baseline, options.sequences);
    if (!b) return b.error();
    baseline_pairs = std::move(b.value());
  }

  ReviewSession session(options, schema);
  session.confusion_ = emptyConfusion(schema);
  bool with_border = options.border_iou;
  for (std::size_t i = 0; i < pairs->size(); ++i) {
    ReviewedScan scan;
    scan.pair = (*pairs)[i];
    scan.scan_path = (fs::path(options.dataset) / "sequences" / scan.pair.sequence / "velodyne" /
                      (scan.pair.frame + ".bin"))
                         .string();
    if (with_baseline) scan.baseline_path = baseline_pairs[i].pred_path;
    // Border IoU needs the points of every scan; without them the review has no border figure.
    if (!fs::exists(scan.scan_path)) with_border = false;
    session.scans_.push_back(std::move(scan));
  }

  ModelTally pred_tally(schema, options.min_points), base_tally(schema, options.min_points);
  for (std::size_t i = 0; i < session.scans_.size(); ++i) {
    if (cancel && *cancel) return badInput("review: cancelled");
    ReviewedScan& scan = session.scans_[i];
    auto gt = readLabelFile(scan.pair.gt_path);
    if (!gt) return gt.error();
    std::optional<ProjectedScan> projected;
    if (with_border) {
      auto points = readPointCloud(scan.scan_path);
      if (!points) return points.error();
      if (points->size() != gt->size()) {
        return badInput(scan.scan_path + ": " + std::to_string(points->size()) + " points but " +
                        scan.pair.gt_path + " holds " + std::to_string(gt->size()) + " labels");
      }
      projected = projectScan(*points, ProjectionConfig());
    }
    const RangeImage* image = projected ? &projected->image : nullptr;
    auto score = addScan(pred_tally, schema, i, *gt, scan.pair.pred_path, image, &scan.confusion);
    if (!score) return score.error();
    const Status summed = session.confusion_.add(scan.confusion);
    if (!summed) return summed.error();
    scan.score = *score;
    if (with_baseline) {
      auto base = addScan(base_tally, schema, i, *gt, scan.baseline_path, image);
      if (!base) return base.error();
      scan.baseline_score = *base;
    }
    if (progress) progress(i + 1, session.scans_.size());
  }
  session.prediction_ = finish(pred_tally, with_border);
  if (with_baseline) session.baseline_ = finish(base_tally, with_border);
  return session;
}

int ReviewSession::find(const std::string& sequence, const std::string& frame) const {
  for (std::size_t i = 0; i < scans_.size(); ++i) {
    if (scans_[i].pair.sequence == sequence && scans_[i].pair.frame == frame) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

std::vector<std::size_t> ReviewSession::worstFirst() const {
  std::vector<ScanScore> scores;
  scores.reserve(scans_.size());
  for (const ReviewedScan& s : scans_) scores.push_back(s.score);
  return rankWorstFirst(scores);
}

Result<PointErrorMap> ReviewSession::errorMap(std::size_t index) const {
  if (index >= scans_.size()) return badInput("review: no scan " + std::to_string(index));
  const ReviewedScan& scan = scans_[index];
  auto gt = readLabelFile(scan.pair.gt_path);
  if (!gt) return gt.error();
  auto pred = readLabelFile(scan.pair.pred_path, gt->size());
  if (!pred) return pred.error();
  std::optional<PanopticLabels> baseline;
  if (!scan.baseline_path.empty()) {
    auto b = readLabelFile(scan.baseline_path, gt->size());
    if (!b) return b.error();
    baseline = std::move(b.value());
  }
  return classifyPointErrors(*gt, *pred, baseline ? &*baseline : nullptr, schema_);
}

Result<std::vector<int32_t>> ReviewSession::confusionCellPoints(std::size_t index, int row,
                                                                int column) const {
  if (index >= scans_.size()) return badInput("review: no scan " + std::to_string(index));
  const ReviewedScan& scan = scans_[index];
  auto gt = readLabelFile(scan.pair.gt_path);
  if (!gt) return gt.error();
  auto pred = readLabelFile(scan.pair.pred_path, gt->size());
  if (!pred) return pred.error();
  return pointsOfConfusionCell(schema_, *gt, *pred, row, column);
}

}  // namespace lps

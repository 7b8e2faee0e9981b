#include "model/review/ReviewSession.h"

#include <filesystem>

#include "model/io/LabelFile.h"
#include "model/metrics/DatasetEvaluation.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

ReviewedModel modelOf(const DatasetEvaluation& evaluation, const LabelSchema& schema) {
  ReviewedModel model;
  model.scores = panopticScores(evaluation.counts, schema);
  model.border = evaluation.border;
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
    scan.scan_path = velodynePathOf(options.dataset, scan.pair);
    if (with_baseline) scan.baseline_path = baseline_pairs[i].pred_path;
    // Border IoU needs the points of every scan; without them the review has no border figure.
    if (!fs::exists(scan.scan_path)) with_border = false;
    session.scans_.push_back(std::move(scan));
  }

  // The same evaluation as `lps eval`, once per model; progress counts both passes.
  const DatasetEvaluationOptions evaluation_options = DatasetEvaluationOptions()
                                                          .minPoints(options.min_points)
                                                          .borderIoU(with_border, options.dataset);
  const std::size_t passes = with_baseline ? 2 : 1;
  auto evaluate = [&](const std::vector<EvaluationPair>& model_pairs, std::size_t pass,
                      ScanCountsObserver on_scan_counts = {}) -> Result<DatasetEvaluation> {
    EvaluationProgress pass_progress;
    if (progress) {
      pass_progress = [&progress, pass, passes](std::size_t done, std::size_t total) {
        progress(pass * total + done, passes * total);
      };
    }
    DatasetEvaluationOptions pass_options = evaluation_options;
    pass_options.on_scan_counts = std::move(on_scan_counts);
    auto evaluated = evaluateDataset(model_pairs, schema, pass_options, pass_progress, cancel);
    if (!evaluated && cancel && *cancel) return badInput("review: cancelled");
    return evaluated;
  };
  // Each scan's confusion matrix from the counts the evaluation makes anyway (one index per
  // scan, so workers never write the same one).
  auto prediction =
      evaluate(*pairs, 0, [&session, &schema](std::size_t i, const PanopticCounts& c) {
        session.scans_[i].confusion = confusionFromCounts(c, schema);
      });
  if (!prediction) return prediction.error();
  for (std::size_t i = 0; i < session.scans_.size(); ++i) {
    session.scans_[i].score = prediction->scan_scores[i];
    const Status summed = session.confusion_.add(session.scans_[i].confusion);
    if (!summed) return summed.error();
  }
  session.prediction_ = modelOf(*prediction, schema);
  if (with_baseline) {
    auto baseline = evaluate(baseline_pairs, 1);
    if (!baseline) return baseline.error();
    for (std::size_t i = 0; i < session.scans_.size(); ++i) {
      session.scans_[i].baseline_score = baseline->scan_scores[i];
    }
    session.baseline_ = modelOf(*baseline, schema);
  }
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

namespace {

// A review scan's labels read again: ground truth, prediction and (when the review has one) the
// baseline, each checked against the ground truth's point count.
struct ReviewLabels {
  PanopticLabels gt, pred;
  std::optional<PanopticLabels> baseline;
};

Result<ReviewLabels> readReviewLabels(const std::vector<ReviewedScan>& scans, std::size_t index,
                                      bool with_baseline) {
  if (index >= scans.size()) return badInput("review: no scan " + std::to_string(index));
  const ReviewedScan& scan = scans[index];
  auto gt = readLabelFile(scan.pair.gt_path);
  if (!gt) return gt.error();
  auto pred = readLabelFile(scan.pair.pred_path, gt->size());
  if (!pred) return pred.error();
  ReviewLabels labels{std::move(gt.value()), std::move(pred.value()), std::nullopt};
  if (with_baseline && !scan.baseline_path.empty()) {
    auto b = readLabelFile(scan.baseline_path, labels.gt.size());
    if (!b) return b.error();
    labels.baseline = std::move(b.value());
  }
  return labels;
}

}  // namespace

Result<PointErrorMap> ReviewSession::errorMap(std::size_t index) const {
  auto labels = readReviewLabels(scans_, index, true);
  if (!labels) return labels.error();
  return classifyPointErrors(labels->gt, labels->pred,
                             labels->baseline ? &*labels->baseline : nullptr, schema_);
}

Result<std::vector<int32_t>> ReviewSession::confusionCellPoints(std::size_t index, int row,
                                                                int column) const {
  auto labels = readReviewLabels(scans_, index, false);
  if (!labels) return labels.error();
  return pointsOfConfusionCell(schema_, labels->gt, labels->pred, row, column);
}

}  // namespace lps

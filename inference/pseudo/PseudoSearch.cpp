#include "inference/pseudo/PseudoSearch.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "inference/pseudo/ControlParameterTable.h"
#include "inference/pseudo/PseudoLabelGenerator.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/metrics/PanopticEvaluator.h"

namespace lps::inference {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

Result<PseudoSearchReport> runPseudoSearch(const PseudoSearchOptions& o, const ControlGrid& grid,
                                           const LabelSchema& schema) {
  const auto start = Clock::now();
  if (grid.size() == 0) return badInput("pseudo search: the grid is empty");
  auto dataset = SemanticKittiDataset::open(o.dataset, o.sequences);
  if (!dataset) return dataset.error();
  std::vector<ScanEntry> scans;
  for (const ScanEntry& e : dataset->allScans()) {
    if (e.has_labels) scans.push_back(e);
  }
  if (o.max_scans > 0 && scans.size() > o.max_scans) scans.resize(o.max_scans);
  if (scans.empty()) {
    return badInput(o.dataset + ": no labelled scans to search on in the chosen sequences");
  }
  auto generator = PseudoLabelGenerator::load(o.model, schema, o.threads, o.knn);
  if (!generator) return generator.error();

  const std::vector<ControlParameters> points = grid.points();
  const PanopticEvaluator evaluator(schema, PanopticEvaluatorOptions().minPoints(o.min_points));
  std::vector<PanopticCounts> counts(points.size(), PanopticCounts(schema.numLearningClasses()));
  std::vector<double> seconds(points.size(), 0.0);
  PseudoSearchReport report;
  for (const ScanEntry& entry : scans) {
    auto scan = SemanticKittiDataset::loadScan(entry);
    if (!scan) return scan.error();
    auto gt = SemanticKittiDataset::loadLabels(entry, scan->size());
    if (!gt) return gt.error();
    auto cached = generator->prepare(*scan);
    if (!cached) return cached.error();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double network_before = cached->networkSeconds();
      const auto point_start = Clock::now();
      const Prediction prediction = cached->predict(points[i]);
      auto scan_counts = evaluator.countScan(*gt, prediction.labels);
      if (!scan_counts) return badInput(entry.label_path + ": " + scan_counts.message());
      counts[i].merge(*scan_counts);
      const double spent = secondsSince(point_start);
      seconds[i] += spent;
      report.post_processing_seconds += spent - (cached->networkSeconds() - network_before);
    }
    report.detection_runs += cached->detectionRuns();
    report.network_seconds += cached->networkSeconds();
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    report.points.push_back(scoreGridPoint(points[i], counts[i], schema, o.pq_cutoff));
    report.points.back().seconds = seconds[i];
  }
  report.best = bestGridPoint(report.points);
  report.scans = scans.size();
  report.total_seconds = secondsSince(start);
  return report;
}

std::string gridSearchCsv(const PseudoSearchReport& report) {
  std::ostringstream s;
  s << std::setprecision(10);
  for (const auto& field : controlParameterFields()) s << field.name << ",";
  s << "tp,fp,fn,pq,objective,meets_cutoff,best,seconds\n";
  for (std::size_t i = 0; i < report.points.size(); ++i) {
    const GridPointScore& p = report.points[i];
    for (const auto& field : controlParameterFields()) s << field.get(p.controls) << ",";
    s << p.tp << "," << p.fp << "," << p.fn << "," << p.pq << ",";
    if (std::isfinite(p.objective)) {
      s << p.objective;
    } else {
      s << "-inf";
    }
    s << "," << (p.meets_cutoff ? 1 : 0) << "," << (static_cast<int>(i) == report.best ? 1 : 0)
      << "," << p.seconds << "\n";
  }
  return s.str();
}

}  // namespace lps::inference

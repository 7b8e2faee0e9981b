#include "inference/pseudo/PseudoSearch.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "inference/pseudo/ControlParameterTable.h"
#include "inference/pseudo/PseudoLabelGenerator.h"
#include "inference/pseudo/Sha256.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/metrics/PanopticEvaluator.h"

namespace lps::inference {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

std::string controlGridKey(const std::vector<ControlParameters>& points) {
  std::string text;
  char buffer[64];
  for (const ControlParameters& p : points) {
    for (const auto& field : controlParameterFields()) {
      std::snprintf(buffer, sizeof buffer, "%a ", field.get(p));
      text += buffer;
    }
    text += "\n";
  }
  return sha256Hex(text);
}

Result<PseudoSearchTallies> searchShard(const PseudoSearchOptions& o, const ControlGrid& grid,
                                        const LabelSchema& schema) {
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
  PseudoSearchTallies tallies;
  tallies.schema_name = schema.name();
  tallies.min_points = o.min_points;
  tallies.search_scans = static_cast<int64_t>(scans.size());
  tallies.grid_key = controlGridKey(points);
  tallies.counts.assign(points.size(), PanopticCounts(schema.numLearningClasses()));
  tallies.seconds.assign(points.size(), 0.0);
  for (std::size_t position : shardPositions(scans.size(), o.shard)) {
    const ScanEntry& entry = scans[position];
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
      // At the scan's place in the whole list: merged shards add IoUs in one process's order.
      const Status merged =
          tallies.counts[i].merge(scan_counts->atScanPosition(static_cast<int64_t>(position)));
      if (!merged) return internalError(merged.message());
      const double spent = secondsSince(point_start);
      tallies.seconds[i] += spent;
      tallies.post_processing_seconds += spent - (cached->networkSeconds() - network_before);
    }
    tallies.detection_runs += cached->detectionRuns();
    tallies.network_seconds += cached->networkSeconds();
  }
  return tallies;
}

PseudoSearchReport scorePseudoSearch(const ControlGrid& grid, const PseudoSearchTallies& tallies,
                                     const LabelSchema& schema, double pq_cutoff,
                                     double total_seconds) {
  const std::vector<ControlParameters> points = grid.points();
  PseudoSearchReport report;
  for (std::size_t i = 0; i < points.size() && i < tallies.counts.size(); ++i) {
    report.points.push_back(scoreGridPoint(points[i], tallies.counts[i], schema, pq_cutoff));
    report.points.back().seconds = tallies.seconds[i];
  }
  report.best = bestGridPoint(report.points);
  report.scans = tallies.counts.empty() ? 0 : static_cast<std::size_t>(tallies.counts[0].scans);
  report.detection_runs = static_cast<int>(tallies.detection_runs);
  report.network_seconds = tallies.network_seconds;
  report.post_processing_seconds = tallies.post_processing_seconds;
  report.total_seconds = total_seconds;
  return report;
}

Result<PseudoSearchReport> runPseudoSearch(const PseudoSearchOptions& o, const ControlGrid& grid,
                                           const LabelSchema& schema) {
  const auto start = Clock::now();
  auto tallies = searchShard(o, grid, schema);
  if (!tallies) return tallies.error();
  return scorePseudoSearch(grid, *tallies, schema, o.pq_cutoff, secondsSince(start));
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

// `lps stats`: measures a labelled dataset (class shares, range / remission / height per class,
// instances, return rate per unfolded row), optionally next to a second one and as a plot.

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/lps/CliSupport.h"
#include "app/lps/StatsReport.h"
#include "app/lps/Subcommands.h"
#include "model/io/AtomicFile.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/statistics/DatasetMeasurement.h"
#include "model/statistics/StatisticsComparison.h"
#include "model/statistics/StatisticsPlot.h"

namespace lps::cli {
namespace {

struct StatsOptions {
  std::string dataset;
  std::string sequences;
  std::string compare;
  std::string compare_sequences;
  std::string plot_path;
  std::string schema_path;
  std::size_t max_scans = 0;
  bool json = false;
};

Result<DatasetMeasurement> measure(const std::string& root, const std::string& sequences,
                                   const StatsOptions& o, const LabelSchema& schema) {
  DatasetMeasurementOptions options =
      DatasetMeasurementOptions().setSequences(parseSequenceList(sequences)).maxScans(o.max_scans);
  auto m = measureDataset(root, schema, options);
  if (!m) return m;
  if (m->scans_without_labels > 0) {
    warn(root + ": " + std::to_string(m->scans_without_labels) +
         " scans without labels/NNNNNN.label are left out");
  }
  const DatasetStatistics& s = m->statistics;
  if (s.unknown_label_points > 0) {
    warn(root + ": " + std::to_string(s.unknown_label_points) +
         " points carry raw ids the schema's learning_map does not know; counted as " +
         schema.learningName(0));
  }
  if (s.clamped_values > 0) {
    const StatisticsOptions& b = s.measured_with;
    std::ostringstream extents;
    extents << "range 0 to " << b.range_max << " m, remission " << b.remission_min << " to "
            << b.remission_max << ", height " << b.height_min << " to " << b.height_max << " m";
    warn(root + ": " + std::to_string(s.clamped_values) +
         " range, remission or height values lie outside the histograms (" + extents.str() +
         "); quantiles that fall there are clamped");
  }
  return m;
}

// "sim" for .../sim, "semantickitti" for .../semantickitti/ (the plot's legend).
std::string shortName(const std::string& root) {
  std::filesystem::path p(root);
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

Status writePlot(const StatsOptions& o, const DatasetMeasurement& dataset,
                 const DatasetMeasurement* other) {
  std::vector<StatisticsPlotSeries> series = {{shortName(o.dataset), &dataset.statistics}};
  if (other) series.push_back({shortName(o.compare) + " (other)", &other->statistics});
  auto png = renderStatisticsPlotPng(series);
  if (!png) return png.error();
  return writeFileAtomically(o.plot_path, png->data(), png->size());
}

int runStats(const StatsOptions& o) {
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  auto dataset = measure(o.dataset, o.sequences, o, *schema);
  if (!dataset) return fail(dataset.error());
  std::optional<DatasetMeasurement> other;
  if (!o.compare.empty()) {
    auto measured = measure(o.compare, o.compare_sequences, o, *schema);
    if (!measured) return fail(measured.error());
    other = std::move(*measured);
  }
  if (!o.plot_path.empty()) {
    const Status written = writePlot(o, *dataset, other ? &*other : nullptr);
    if (!written) return fail(written.error());
  }
  if (other) {
    const StatisticsComparison comparison(dataset->statistics, other->statistics);
    if (o.json) {
      std::cout << comparisonJson(*dataset, *other, comparison).dump(2) << "\n";
    } else {
      printComparison(std::cout, dataset->statistics, other->statistics, comparison);
    }
  } else if (o.json) {
    std::cout << statisticsJson(*dataset).dump(2) << "\n";
  } else {
    printStatistics(std::cout, dataset->statistics);
  }
  return kSuccess;
}

}  // namespace

void addStatsCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<StatsOptions>(
      app, run, "stats",
      "Class shares, range / remission / height per class, instances and per-row return rate "
      "of a labelled dataset, optionally compared with another",
      runStats);
  cmd->add_option("dataset", options->dataset,
                  "DATASET with sequences/NN/{velodyne,labels}/ (or one sequence folder)")
      ->required();
  cmd->add_option("--sequences", options->sequences,
                  "Comma-separated sequences of DATASET, e.g. 00,01 (default: all)");
  cmd->add_option("--compare", options->compare,
                  "OTHER_DATASET to print beside DATASET, with DATASET - OTHER per figure");
  cmd->add_option("--compare-sequences", options->compare_sequences,
                  "Sequences of OTHER_DATASET (default: all)");
  cmd->add_option("--max-scans", options->max_scans,
                  "Measure at most N labelled scans per dataset, evenly spaced (default: all)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--plot", options->plot_path,
                  "Also write a PNG: class shares as bars, return rate per row as curves");
  addSchemaOption(cmd, options->schema_path);
  cmd->add_flag("--json", options->json, "Print one JSON object (shares as fractions 0..1)");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addStatsCommand);

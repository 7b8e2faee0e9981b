// `lps interactive-eval`: click-to-segment (model/assist/ClickSegmentation.h) measured with the
// click robot over every labelled thing instance of a dataset's labelled scans: IoU after 1, 3,
// 5 clicks and NoC@80/85/90, over all thing instances and per class.

#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/lps/AssistInput.h"
#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "model/assist/InteractiveScore.h"
#include "model/assist/ScanPointGraph.h"

namespace lps::cli {
namespace {

struct InteractiveEvalOptions {
  std::string dataset;
  std::string sequences;
  std::string schema_path;
  bool json = false;
  InteractiveOptions clicks;
  PointGraphOptions graph;
};

nlohmann::json summaryJson(const InteractiveSummary& s) {
  return {{"instances", s.instances},
          {"iou_at_1", s.iou_at_1},
          {"iou_at_3", s.iou_at_3},
          {"iou_at_5", s.iou_at_5},
          {"noc_80", s.noc_80},
          {"noc_85", s.noc_85},
          {"noc_90", s.noc_90},
          {"ms_per_click", s.ms_per_click},
          {"max_ms_per_click", s.max_ms_per_click}};
}

int runInteractiveEval(const InteractiveEvalOptions& o) {
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  auto scans = listAssistScans(o.dataset, o.sequences);
  if (!scans) return fail(scans.error());
  std::vector<InstanceClicks> all;
  std::size_t scored = 0;
  double graph_seconds = 0;
  for (const ScanEntry& entry : *scans) {
    if (!entry.has_labels) continue;
    auto scan = SemanticKittiDataset::loadScan(entry);
    if (!scan) return fail(scan.error());
    auto labels = SemanticKittiDataset::loadLabels(entry, scan->size());
    if (!labels) return fail(labels.error());
    const auto start = std::chrono::steady_clock::now();
    const PointGraph graph = scanPointGraph(*scan, {}, o.graph);
    graph_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::vector<InstanceClicks> found = evaluateClicks(graph, *labels, *schema, o.clicks);
    all.insert(all.end(), found.begin(), found.end());
    ++scored;
  }
  if (scored == 0) return fail(badInput(o.dataset + " has no labelled scans to measure on"));
  const int max_clicks = o.clicks.max_clicks;
  const InteractiveSummary total = summarise(all, -1, max_clicks, "all");
  std::vector<InteractiveSummary> classes;
  for (int c : schema->thingClasses()) {
    InteractiveSummary s = summarise(all, c, max_clicks, schema->learningName(c));
    if (s.instances) classes.push_back(s);
  }
  if (o.json) {
    nlohmann::json j = summaryJson(total);
    j["scans"] = scored;
    j["max_clicks"] = max_clicks;
    j["min_points"] = o.clicks.min_points;
    j["graph_ms_per_scan"] = 1000 * graph_seconds / scored;
    j["classes"] = nlohmann::json::object();
    for (const InteractiveSummary& s : classes) j["classes"][s.name] = summaryJson(s);
    std::cout << j.dump(2) << "\n";
    return kSuccess;
  }
  std::cout << scored << " labelled scans, graph " << std::fixed << std::setprecision(1)
            << 1000 * graph_seconds / scored << " ms per scan\n";
  classes.push_back(total);
  for (const InteractiveSummary& s : classes) {
    std::cout << "  " << std::left << std::setw(14) << s.name << std::right << std::setw(5)
              << s.instances << " instances  IoU@1/3/5 " << std::setprecision(3) << s.iou_at_1
              << " " << s.iou_at_3 << " " << s.iou_at_5 << "  NoC@80/85/90 " << std::setprecision(2)
              << s.noc_80 << " " << s.noc_85 << " " << s.noc_90 << "  " << std::setprecision(1)
              << s.ms_per_click << " ms per click (max " << s.max_ms_per_click << ")\n";
  }
  return kSuccess;
}

}  // namespace

void addInteractiveEvalCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<InteractiveEvalOptions>(
      app, run, "interactive-eval",
      "Measure click-to-segment with the click robot on every labelled thing instance: IoU "
      "after 1, 3, 5 clicks and NoC@80/85/90",
      runInteractiveEval);
  cmd->add_option("--dataset", options->dataset, "DATASET with sequences/NN/ (or one sequence)")
      ->required();
  cmd->add_option("--sequences", options->sequences,
                  "Comma-separated sequences of DATASET (default: all)");
  cmd->add_option("--max-clicks", options->clicks.max_clicks, "Clicks per instance at most")
      ->check(CLI::Range(5, 100));
  cmd->add_option("--min-points", options->clicks.min_points,
                  "Smallest labelled instance that is measured (default 50)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-cost", options->clicks.segmentation.max_cost,
                  "Geodesic reach of a positive click, metres")
      ->check(CLI::Range(0.1, 100.0));
  cmd->add_option("--boundary-power", options->clicks.segmentation.boundary_power,
                  "Which click a point goes to: the cheapest by edge costs to this power "
                  "(1 = plain geodesic; model/assist/ClickSegmentation.h)")
      ->check(CLI::Range(1.0, 16.0));
  cmd->add_option("--normal-weight", options->graph.normal_weight,
                  "Edge cost factor 1 + w (1 - |n_a . n_b|)")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--region-penalty", options->graph.region_penalty,
                  "Edge cost, metres, between ground and not ground")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--uncertain-penalty", options->graph.uncertain_penalty,
                  "Edge cost, metres, into or out of the points the ground's upright step took "
                  "out (model/assist/ClickGroundPrior.h)")
      ->check(CLI::Range(0.0, 100.0));
  addSchemaOption(cmd, options->schema_path);
  cmd->add_flag("--json", options->json,
                "Print one JSON object: iou_at_1, iou_at_3, iou_at_5, noc_80, noc_85, noc_90, "
                "instances, ms_per_click, max_ms_per_click over all thing instances and per class "
                "under classes; scans, graph_ms_per_scan");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addInteractiveEvalCommand);

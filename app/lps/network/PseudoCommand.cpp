// `lps pseudo search` and `lps pseudo generate`: the regularised pseudo-label framework
// (REFERENCE.md section 7). search tunes the control parameters on labelled validation scans;
// generate labels unlabelled scans with the chosen setting and drops what is likely wrong.

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "inference/pseudo/ControlGrid.h"
#include "inference/pseudo/ControlParameterTable.h"
#include "inference/pseudo/PseudoGenerate.h"
#include "inference/pseudo/PseudoSearch.h"
#include "model/io/AtomicFile.h"
#include "model/io/SemanticKittiDataset.h"

namespace lps::cli {
namespace {

namespace fs = std::filesystem;
using namespace lps::inference;

struct SearchCliOptions {
  PseudoSearchOptions search;
  std::string sequences, grid_path, out = "pseudo-search.csv", best_path, schema_path;
  bool json = false;
};

struct GenerateCliOptions {
  PseudoGenerateOptions generate;
  std::string sequences, schema_path;
  int64_t p_limit = 50;
  bool json = false;
};

nlohmann::json paramsJson(const ControlParameters& c) {
  nlohmann::json j;
  for (const auto& field : controlParameterFields()) {
    if (field.integer) {
      j[field.name] = static_cast<int64_t>(field.get(c));
    } else {
      j[field.name] = field.get(c);
    }
  }
  return j;
}

nlohmann::json pointJson(const GridPointScore& p) {
  return {{"params", paramsJson(p.controls)},
          {"tp", p.tp},
          {"fp", p.fp},
          {"fn", p.fn},
          {"pq", p.pq},
          {"objective",
           std::isfinite(p.objective) ? nlohmann::json(p.objective) : nlohmann::json(nullptr)},
          {"seconds", p.seconds}};
}

int runSearch(SearchCliOptions o) {
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  ControlGrid grid = defaultControlGrid();
  if (!o.grid_path.empty()) {
    auto loaded = loadControlGrid(o.grid_path);
    if (!loaded) return fail(loaded.error());
    grid = *loaded;
  }
  o.search.sequences = parseSequenceList(o.sequences);
  if (o.best_path.empty()) {
    o.best_path = (fs::path(o.out).parent_path() / "best-params.yaml").string();
  }
  for (const std::string& file : {o.out, o.best_path}) {
    const fs::path folder = fs::path(file).parent_path();
    std::error_code ec;
    if (!folder.empty()) fs::create_directories(folder, ec);
    if (ec) return fail(badInput(folder.string() + ": cannot create: " + ec.message()));
  }
  auto report = runPseudoSearch(o.search, grid, *schema);
  if (!report) return fail(report.error());
  const std::string csv = gridSearchCsv(*report);
  if (auto s = writeFileAtomically(o.out, csv.data(), csv.size()); !s) return fail(s.error());
  const bool found = report->best >= 0;
  if (found) {
    if (auto s = writeControlParameters(o.best_path, report->points[report->best].controls); !s) {
      return fail(s.error());
    }
  }
  if (o.json) {
    nlohmann::json j = {
        {"scans", report->scans},
        {"grid_points", report->points.size()},
        {"pq_cutoff", o.search.pq_cutoff},
        {"seconds", report->total_seconds},
        {"seconds_per_grid_point", report->secondsPerGridPoint()},
        {"network_seconds", report->network_seconds},
        {"post_processing_seconds", report->post_processing_seconds},
        {"detection_runs", report->detection_runs},
        {"csv", o.out},
        {"best_params", found ? nlohmann::json(o.best_path) : nlohmann::json()},
        {"best", found ? pointJson(report->points[report->best]) : nlohmann::json()}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "searched " << report->points.size() << " settings on " << report->scans
              << " scans in " << std::setprecision(4) << report->total_seconds << " s ("
              << report->secondsPerGridPoint() << " s per setting; network "
              << report->network_seconds << " s, " << report->detection_runs
              << " detection passes)\nresults " << o.out << "\n";
    if (found) {
      const GridPointScore& b = report->points[report->best];
      std::cout << "best: (TP - FP) / TP = " << b.objective << " (TP " << b.tp << ", FP " << b.fp
                << ", FN " << b.fn << ", PQ " << b.pq * 100 << "%)\nparams " << o.best_path << "\n";
    }
  }
  if (!found) {
    return fail(
        badInput("pseudo search: no setting reached PQ >= " + std::to_string(o.search.pq_cutoff) +
                 " with a true positive (see " + o.out + ")"));
  }
  return kSuccess;
}

int runGenerate(GenerateCliOptions o) {
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  if (!o.generate.params_path.empty()) {
    auto controls = loadControlParameters(o.generate.params_path);
    if (!controls) return fail(controls.error());
    o.generate.controls = *controls;
  }
  o.generate.sequences = parseSequenceList(o.sequences);
  o.generate.p_limit = static_cast<std::size_t>(o.p_limit);
  const bool json = o.json;
  auto report = generatePseudoLabels(o.generate, *schema, [json](std::size_t done, std::size_t n) {
    if (!json) std::cerr << "\rlabelled " << done << "/" << n << std::flush;
  });
  if (!json) std::cerr << "\n";
  if (!report) return fail(report.error());
  const PseudoLabelCounts& c = report->counts;
  if (json) {
    nlohmann::json j = {{"manifest", report->manifest_path},
                        {"model_sha256", report->model_sha256},
                        {"scans", c.scans},
                        {"points", c.points},
                        {"points_labelled", c.points_labelled},
                        {"points_dropped_below_softmax", c.points_below_softmax},
                        {"points_dropped_in_small_instances", c.points_in_small_instances},
                        {"instances_kept", c.instances_kept},
                        {"instances_dropped_below_p_limit", c.instances_below_p_limit},
                        {"instances_dropped_below_softmax", c.instances_below_softmax},
                        {"seconds", report->seconds}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "pseudo-labelled " << c.scans << " scans in " << std::setprecision(4)
              << report->seconds << " s: " << c.points_labelled << " of " << c.points
              << " points labelled (" << c.points_below_softmax << " below the softmax threshold, "
              << c.points_in_small_instances << " in instances under P_limit); instances kept "
              << c.instances_kept << ", dropped " << c.instances_below_p_limit << " (P_limit) and "
              << c.instances_below_softmax << " (softmax)\nmanifest " << report->manifest_path
              << "\n";
  }
  return kSuccess;
}

void addSearch(CLI::App& parent, Runner& run) {
  auto o = std::make_shared<SearchCliOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "search", "Grid-search the control parameters: max (TP - FP) / TP subject to PQ >= cutoff");
  cmd->add_option("--model", o->search.model, "Trained model .h5 (the pseudo-label generator)")
      ->required();
  cmd->add_option("--dataset", o->search.dataset, "Labelled SemanticKITTI-layout dataset")
      ->required();
  cmd->add_option("--sequences", o->sequences, "Validation sequences, e.g. 08");
  cmd->add_option("--pq-cutoff", o->search.pq_cutoff, "Lowest PQ (0..1) a setting may have")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--grid", o->grid_path, "Grid YAML (parameter: value or list)");
  cmd->add_option("--out", o->out, "CSV of every setting tried");
  cmd->add_option("--best", o->best_path, "Best params YAML (default best-params.yaml by --out)");
  cmd->add_option("--max-scans", o->search.max_scans, "Use at most this many scans (0 = all)");
  cmd->add_option("--min-points", o->search.min_points, "Smallest FP/FN segment (points)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", o->search.threads, "CPU threads")->check(CLI::Range(1, 256));
  cmd->add_option("--schema", o->schema_path, "Label schema YAML (default: SemanticKITTI)");
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  cmd->callback([o, &run] { run = [o] { return runSearch(*o); }; });
}

void addGenerate(CLI::App& parent, Runner& run) {
  auto o = std::make_shared<GenerateCliOptions>();
  auto& g = o->generate;
  CLI::App* cmd = parent.add_subcommand(
      "generate", "Write regularised pseudo labels, candidate tables and a manifest");
  cmd->add_option("--model", g.model, "Trained model .h5")->required();
  cmd->add_option("--params", g.params_path,
                  "Params YAML from `pseudo search` (default: defaults)");
  cmd->add_option("--dataset", g.dataset, "SemanticKITTI-layout dataset (labels not needed)")
      ->required();
  cmd->add_option("--sequences", o->sequences, "e.g. 00,01 (default: all)");
  cmd->add_option("--out", g.out, "Output dataset folder")->required();
  cmd->add_option("--p-limit", o->p_limit, "Drop instances with fewer points (0 = keep all)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", g.threads, "CPU threads")->check(CLI::Range(1, 256));
  cmd->add_option("--schema", o->schema_path, "Label schema YAML (default: SemanticKITTI)");
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  cmd->callback([o, &run] { run = [o] { return runGenerate(*o); }; });
}

}  // namespace

void addPseudoCommand(CLI::App& app, Runner& run) {
  CLI::App* cmd = app.add_subcommand("pseudo", "Regularised pseudo labels for unlabelled scans");
  cmd->require_subcommand(1);
  addSearch(*cmd, run);
  addGenerate(*cmd, run);
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addPseudoCommand);

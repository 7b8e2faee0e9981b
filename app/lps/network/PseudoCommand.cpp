// `lps pseudo search` and `lps pseudo generate`: the regularised pseudo-label framework
// (REFERENCE.md section 7). search tunes the control parameters on labelled validation scans;
// generate labels unlabelled scans with the chosen setting and drops what is likely wrong.
// Batch use: both take --shard K/N or run under mpirun. generate skips complete scans (unless
// --force) and assembles candidates.csv and manifest.json once every scan is complete: rank 0
// after the others are done, or whichever shard finishes the set (or `generate --merge`).
// search gathers every rank's per-setting tallies on rank 0 (or --tallies-out per shard and
// `search --merge-tallies`), so its CSV and best setting equal one process's.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "app/lps/BatchSharding.h"
#include "app/lps/CliSupport.h"
#include "app/lps/ProcessGroup.h"
#include "app/lps/Subcommands.h"
#include "inference/pseudo/ControlGrid.h"
#include "inference/pseudo/ControlParameterTable.h"
#include "inference/pseudo/PseudoGenerate.h"
#include "inference/pseudo/PseudoSearch.h"
#include "inference/pseudo/PseudoSearchTallies.h"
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
  BatchShardOptions batch;
  std::string tallies_out;
  std::vector<std::string> merge_tallies;
};

struct GenerateCliOptions {
  PseudoGenerateOptions generate;
  std::string sequences, schema_path;
  int64_t p_limit = 50;
  bool json = false;
  BatchShardOptions batch;
  bool merge_only = false;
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

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

Result<ControlGrid> gridOf(const SearchCliOptions& o) {
  if (o.grid_path.empty()) return defaultControlGrid();
  return loadControlGrid(o.grid_path);
}

// CSV, best params and the summary of the search's tallies (of this shard when incomplete:
// then only --tallies-out).
int reportSearch(SearchCliOptions o, const ControlGrid& grid, const LabelSchema& schema,
                 const PseudoSearchTallies& tallies, double seconds) {
  if (!o.tallies_out.empty()) {
    const std::string text = serialiseSearchTallies(tallies);
    if (auto s = writeFileAtomically(o.tallies_out, text.data(), text.size()); !s) {
      return fail(s.error());
    }
  }
  if (!searchTalliesComplete(tallies)) {
    const int64_t scans = tallies.counts.empty() ? 0 : tallies.counts[0].scans;
    std::cerr << "lps: searched " << scans << " of the " << tallies.search_scans
              << " scans (one shard); tallies in " << o.tallies_out
              << ": combine every shard's with `lps pseudo search --merge-tallies`\n";
    return kSuccess;
  }
  if (o.best_path.empty()) {
    o.best_path = (fs::path(o.out).parent_path() / "best-params.yaml").string();
  }
  for (const std::string& file : {o.out, o.best_path}) {
    const fs::path folder = fs::path(file).parent_path();
    std::error_code ec;
    if (!folder.empty()) fs::create_directories(folder, ec);
    if (ec) return fail(badInput(folder.string() + ": cannot create: " + ec.message()));
  }
  const PseudoSearchReport report =
      scorePseudoSearch(grid, tallies, schema, o.search.pq_cutoff, seconds);
  const std::string csv = gridSearchCsv(report);
  if (auto s = writeFileAtomically(o.out, csv.data(), csv.size()); !s) return fail(s.error());
  const bool found = report.best >= 0;
  if (found) {
    if (auto s = writeControlParameters(o.best_path, report.points[report.best].controls); !s) {
      return fail(s.error());
    }
  }
  if (o.json) {
    nlohmann::json j = {{"scans", report.scans},
                        {"grid_points", report.points.size()},
                        {"pq_cutoff", o.search.pq_cutoff},
                        {"seconds", report.total_seconds},
                        {"seconds_per_grid_point", report.secondsPerGridPoint()},
                        {"network_seconds", report.network_seconds},
                        {"post_processing_seconds", report.post_processing_seconds},
                        {"detection_runs", report.detection_runs},
                        {"csv", o.out},
                        {"best_params", found ? nlohmann::json(o.best_path) : nlohmann::json()},
                        {"best", found ? pointJson(report.points[report.best]) : nlohmann::json()}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "searched " << report.points.size() << " settings on " << report.scans
              << " scans in " << std::setprecision(4) << report.total_seconds << " s ("
              << report.secondsPerGridPoint() << " s per setting; network "
              << report.network_seconds << " s, " << report.detection_runs
              << " detection passes)\nresults " << o.out << "\n";
    if (found) {
      const GridPointScore& b = report.points[report.best];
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

// `lps pseudo search --merge-tallies a b ...`: the results of shards searched separately.
int runSearchMerge(const SearchCliOptions& o) {
  const auto start = Clock::now();
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  auto grid = gridOf(o);
  if (!grid) return fail(grid.error());
  std::optional<PseudoSearchTallies> whole;
  for (const std::string& path : o.merge_tallies) {
    auto text = readWholeFile(path);
    if (!text) return fail(text.error());
    auto part = parseSearchTallies(*text, path);
    if (!part) return fail(part.error());
    if (!whole) {
      whole = std::move(*part);
    } else if (Status s = mergeSearchTallies(*whole, *part, path); !s) {
      return fail(s.error());
    }
  }
  if (whole->grid_key != controlGridKey(grid->points()) || whole->schema_name != schema->name()) {
    return fail(badInput(o.merge_tallies[0] +
                         ": tallies of another grid or schema: pass the --grid and --schema of "
                         "the search"));
  }
  if (!searchTalliesComplete(*whole)) {
    return fail(badInput("the tallies hold " + std::to_string(whole->counts[0].scans) + " of the " +
                         std::to_string(whole->search_scans) +
                         " scans of the search: a shard is missing"));
  }
  return reportSearch(o, *grid, *schema, *whole, secondsSince(start));
}

int runSearch(SearchCliOptions o) {
  if (!o.merge_tallies.empty()) return runSearchMerge(o);
  const auto start = Clock::now();
  ProcessGroup group;
  // Every rank reaches the gather, errors included, so none waits forever.
  Status status = Status::ok();
  auto shard = o.batch.resolveGathered(group, "`lps pseudo search --merge-tallies`");
  if (!shard) status = shard.error();
  if (status && (o.search.model.empty() || o.search.dataset.empty())) {
    status = badInput("--model and --dataset are required (or --merge-tallies)");
  }
  if (status && !shard->isWhole() && group.size() == 1 && o.tallies_out.empty()) {
    status = badInput("--shard needs --tallies-out FILE to keep this shard's tallies");
  }
  auto schema = loadSchema(o.schema_path);
  if (status && !schema) status = schema.error();
  auto grid = gridOf(o);
  if (status && !grid) status = grid.error();
  PseudoSearchTallies mine;
  if (status) {
    o.search.sequences = parseSequenceList(o.sequences);
    o.search.shard = *shard;
    auto searched = searchShard(o.search, *grid, *schema);
    if (searched) {
      mine = std::move(*searched);
    } else {
      status = searched.error();
    }
  }
  if (group.size() == 1) {
    if (!status) return fail(status.error());
    return reportSearch(o, *grid, *schema, mine, secondsSince(start));
  }

  const std::vector<std::string> reports = group.gatherOnRoot(encodeRankReport(
      {status ? "" : status.message(), status ? serialiseSearchTallies(mine) : ""}));
  // Rank 0 reports every rank's error; the others only exit with theirs.
  if (!group.isRoot()) return status ? kSuccess : exitCode(status.error());
  std::optional<PseudoSearchTallies> whole;
  const Status combined =
      combineRankReports(reports, [&](const std::string& who, const std::string& body) {
        auto part = parseSearchTallies(body, who);
        if (!part) return Status(internalError(part.message()));
        if (!whole) {
          whole = std::move(*part);
          return Status::ok();
        }
        return mergeSearchTallies(*whole, *part, who);
      });
  if (!combined) return fail(combined.error());
  return reportSearch(o, *grid, *schema, *whole, secondsSince(start));
}

// What one rank labelled, for rank 0's summary.
std::string encodeGenerateReport(const Status& status, const PseudoGenerateReport& r) {
  return encodeRankReport({status ? "" : status.message(), std::to_string(r.scans_labelled) + " " +
                                                               std::to_string(r.scans_skipped)});
}

void printGenerateSummary(const GenerateCliOptions& o, const PseudoGenerateReport& report,
                          int ranks) {
  const PseudoLabelCounts& c = report.counts;
  if (o.json) {
    nlohmann::json j = {
        {"manifest", report.merged() ? nlohmann::json(report.manifest_path) : nlohmann::json()},
        {"merged", report.merged()},
        {"model_sha256", report.model_sha256},
        {"ranks", ranks},
        {"scans_in_list", report.scans_in_list},
        {"scans_labelled", report.scans_labelled},
        {"scans_skipped", report.scans_skipped},
        {"scans_missing", report.scans_missing},
        {"scans", c.scans},
        {"points", c.points},
        {"points_labelled", c.points_labelled},
        {"points_dropped_below_softmax", c.points_below_softmax},
        {"points_dropped_in_small_instances", c.points_in_small_instances},
        {"points_dropped_off_their_ground", c.points_off_their_ground},
        {"instances_kept", c.instances_kept},
        {"instances_dropped_below_p_limit", c.instances_below_p_limit},
        {"instances_dropped_below_softmax", c.instances_below_softmax},
        {"seconds", report.seconds}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "labelled " << report.scans_labelled << " scans, " << report.scans_skipped
            << " already complete, of " << report.scans_in_list << " in the list";
  if (ranks > 1) std::cout << " (" << ranks << " ranks)";
  std::cout << " in " << std::setprecision(4) << report.seconds << " s\n";
  if (!report.merged()) {
    std::cout << report.scans_missing << " scans of the list are not complete yet: the shard "
              << "that completes the set writes candidates.csv and manifest.json (or run "
              << "`lps pseudo generate --merge`)\n";
    return;
  }
  std::cout << "the set: " << c.scans << " scans, " << c.points_labelled << " of " << c.points
            << " points labelled (" << c.points_below_softmax << " below the softmax threshold, "
            << c.points_in_small_instances << " in instances under P_limit, "
            << c.points_off_their_ground << " off their ground); instances kept "
            << c.instances_kept << ", dropped " << c.instances_below_p_limit << " (P_limit) and "
            << c.instances_below_softmax << " (softmax)\nmanifest " << report.manifest_path << "\n";
}

int runGenerate(GenerateCliOptions o) {
  ProcessGroup group;
  // Every rank reaches the gather, errors included, so none waits forever.
  Status status = Status::ok();
  auto shard = o.batch.resolve(group);
  if (!shard) status = shard.error();
  if (status && o.merge_only && (!shard->isWhole() || o.batch.force)) {
    status = badInput("--merge assembles the whole set: not with --shard, --force or mpirun");
  }
  auto schema = loadSchema(o.schema_path);
  if (status && !schema) status = schema.error();
  if (status && !o.generate.params_path.empty()) {
    auto controls = loadControlParameters(o.generate.params_path);
    if (controls) {
      o.generate.controls = *controls;
    } else {
      status = controls.error();
    }
  }
  o.generate.sequences = parseSequenceList(o.sequences);
  o.generate.p_limit = static_cast<std::size_t>(o.p_limit);
  o.generate.force = o.batch.force;
  o.generate.label = !o.merge_only;
  if (status) o.generate.shard = *shard;
  // Under MPI rank 0 assembles once all ranks are done; otherwise whoever completes the set.
  const bool gathered = group.usesMpi() && group.size() > 1;
  o.generate.merge = !gathered;
  const bool json = o.json;
  const std::string prefix = rankPrefix(group);
  PseudoGenerateReport mine;
  if (status) {
    auto report =
        generatePseudoLabels(o.generate, *schema, [json, prefix](std::size_t done, std::size_t n) {
          if (!json) std::cerr << "\r" << prefix << "labelled " << done << "/" << n << std::flush;
        });
    if (!json && o.generate.label) std::cerr << "\n";
    if (report) {
      mine = std::move(*report);
    } else {
      status = report.error();
    }
  }
  if (!gathered) {
    if (!status) return fail(status.error());
    printGenerateSummary(o, mine, 1);
    return kSuccess;
  }

  const std::vector<std::string> reports = group.gatherOnRoot(encodeGenerateReport(status, mine));
  if (!group.isRoot()) return status ? kSuccess : exitCode(status.error());
  std::size_t labelled = 0, skipped = 0;
  const Status combined =
      combineRankReports(reports, [&](const std::string&, const std::string& body) {
        std::istringstream in(body);
        std::size_t l = 0, k = 0;
        in >> l >> k;
        labelled += l;
        skipped += k;
        return Status::ok();
      });
  if (!combined) return fail(combined.error());
  // Every rank has finished its scans: assemble the tables and the manifest.
  o.generate.label = false;
  auto assembled = generatePseudoLabels(o.generate, *schema);
  if (!assembled) return fail(assembled.error());
  assembled->scans_labelled = labelled;
  assembled->scans_skipped = skipped;
  assembled->seconds += mine.seconds;
  if (!assembled->merged()) {
    return fail(internalError(std::to_string(assembled->scans_missing) +
                              " scans are not complete after every rank finished"));
  }
  printGenerateSummary(o, *assembled, group.size());
  return kSuccess;
}

void addSearch(CLI::App& parent, Runner& run) {
  const auto [cmd, o] = addSubcommand<SearchCliOptions>(
      parent, run, "search",
      "Grid-search the control parameters: max (TP - FP) / TP subject to PQ >= cutoff", runSearch);
  cmd->add_option("--model", o->search.model,
                  "Trained model .h5 (the pseudo-label generator; required unless "
                  "--merge-tallies)");
  cmd->add_option("--dataset", o->search.dataset,
                  "Labelled SemanticKITTI-layout dataset (required unless --merge-tallies)");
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
  addSchemaOption(cmd, o->schema_path);
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  o->batch.addOptions(*cmd, /*resumable=*/false);
  cmd->add_option("--tallies-out", o->tallies_out,
                  "Write the per-setting tallies (of this shard, or merged) to FILE");
  cmd->add_option("--merge-tallies", o->merge_tallies,
                  "CSV and best params from every shard's --tallies-out (same --grid)")
      ->expected(1, -1);
}

void addGenerate(CLI::App& parent, Runner& run) {
  const auto [cmd, o] = addSubcommand<GenerateCliOptions>(
      parent, run, "generate", "Write regularised pseudo labels, candidate tables and a manifest",
      runGenerate);
  auto& g = o->generate;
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
  cmd->add_flag("--ground-consistent", g.ground_consistent,
                "Drop labels the scan's ground segmentation contradicts (ground classes off the "
                "ground, other classes on it)");
  addSchemaOption(cmd, o->schema_path);
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  o->batch.addOptions(*cmd, /*resumable=*/true);
  cmd->add_flag("--merge", o->merge_only,
                "Only assemble candidates.csv and manifest.json from complete scans");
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

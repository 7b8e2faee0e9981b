// `lps cluster`: object candidates of a scan or a dataset (non-ground points joined on a voxel
// grid, model/assist/ObjectClusters.h), with --out written as instance ids (semantic 0), and,
// where labels exist, the share of thing instances one cluster recovers (ClusterScore.h).

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/lps/AssistInput.h"
#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "model/assist/ClusterScore.h"
#include "model/assist/GroundSegmentation.h"
#include "model/assist/ObjectClusters.h"
#include "model/io/LabelFile.h"

namespace lps::cli {
namespace {

struct ClusterOptions {
  std::string input;
  std::string sequences;
  std::string out;
  std::string schema_path;
  float voxel_size = ObjectClusterOptions().voxel_size;
  int min_points = 50;
  bool json = false;
};

struct ClusterTotals {
  std::size_t scans = 0, clusters = 0, scored_scans = 0;
  double seconds = 0;  // ground and clusters
  ClusterScore score;
  nlohmann::json per_scan = nlohmann::json::array();
};

Status processScan(const ScanEntry& entry, const ClusterOptions& o, const LabelSchema& schema,
                   ClusterTotals& totals) {
  auto scan = SemanticKittiDataset::loadScan(entry);
  if (!scan) return scan.error();
  const auto start = std::chrono::steady_clock::now();
  const GroundSegmentation ground = segmentGround(*scan);
  const ObjectClusters clusters =
      clusterObjects(*scan, ground.is_ground, ObjectClusterOptions().voxelSize(o.voxel_size));
  totals.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++totals.scans;
  totals.clusters += clusters.count;
  nlohmann::json sizes = clusters.sizes;
  totals.per_scan.push_back({{"sequence", entry.sequence},
                             {"frame", entry.frame},
                             {"clusters", clusters.count},
                             {"cluster_points", std::move(sizes)}});
  if (entry.has_labels) {
    auto labels = SemanticKittiDataset::loadLabels(entry, scan->size());
    if (!labels) return labels.error();
    auto score = scoreClusters(clusters.cluster_of_point, *labels, schema, o.min_points);
    if (!score) return score.error();
    totals.score += *score;
    ++totals.scored_scans;
  }
  if (!o.out.empty()) {
    if (clusters.count > 0xFFFFu) {
      return badInput(entry.scan_path + ": " + std::to_string(clusters.count) +
                      " clusters do not fit 16-bit instance ids; use a larger --voxel-size");
    }
    const std::string path = assistOutputPath(o.out, "clusters", entry);
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    PanopticLabels ids(scan->size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids.set(i, 0, clusters.cluster_of_point[i]);
    const Status written = writeLabelFile(path, ids);
    if (!written) return written;
  }
  return Status::ok();
}

nlohmann::json recallJson(const ThingClassRecall& r) {
  return {{"thing_recall", r.recall()},
          {"instances", r.instances},
          {"recovered", r.recovered},
          {"over_segmented", r.over_segmented},
          {"under_segmented", r.under_segmented}};
}

int runCluster(const ClusterOptions& o) {
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  auto scans = listAssistScans(o.input, o.sequences);
  if (!scans) return fail(scans.error());
  ClusterTotals t;
  for (const ScanEntry& entry : *scans) {
    const Status done = processScan(entry, o, *schema, t);
    if (!done) return fail(done.error());
  }
  const double ms_per_scan = t.scans ? 1000.0 * t.seconds / t.scans : 0.0;
  const double per_scan = t.scans ? static_cast<double>(t.clusters) / t.scans : 0.0;
  if (o.json) {
    nlohmann::json j = t.scored_scans ? recallJson(t.score.all) : nlohmann::json::object();
    j["scans"] = t.scans;
    j["clusters"] = t.clusters;
    j["clusters_per_scan"] = per_scan;
    j["ms_per_scan"] = ms_per_scan;
    j["scored_scans"] = t.scored_scans;
    j["per_scan"] = t.per_scan;
    if (t.scored_scans) {
      j["min_points"] = o.min_points;
      j["classes"] = nlohmann::json::object();
      for (const ThingClassRecall& c : t.score.classes) {
        if (c.instances > 0) j["classes"][c.name] = recallJson(c);
      }
    }
    std::cout << j.dump(2) << "\n";
    return kSuccess;
  }
  std::cout << t.scans << " scans, " << std::fixed << std::setprecision(1) << per_scan
            << " clusters per scan, " << std::setprecision(2) << ms_per_scan
            << " ms per scan (ground and clusters)\n";
  if (t.scored_scans) {
    std::cout << "thing instances with >= " << o.min_points << " points recovered (IoU > 0.5):\n";
    std::vector<const ThingClassRecall*> rows;
    for (const ThingClassRecall& c : t.score.classes) {
      if (c.instances) rows.push_back(&c);
    }
    rows.push_back(&t.score.all);
    for (const ThingClassRecall* c : rows) {
      std::cout << "  " << std::left << std::setw(14) << c->name << std::right << std::setw(5)
                << c->recovered << " of " << std::setw(5) << c->instances << "  ("
                << std::setprecision(1) << 100 * c->recall() << "%), over-segmented "
                << c->over_segmented << ", under-segmented " << c->under_segmented << "\n";
    }
  }
  return kSuccess;
}

}  // namespace

void addClusterCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<ClusterOptions>(
      app, run, "cluster",
      "Object candidates: non-ground points joined on a voxel grid, scored by the share of "
      "labelled thing instances one cluster matches with IoU > 0.5",
      runCluster);
  addAssistInputOptions(
      cmd, options->input, options->sequences, options->out,
      "Write OUT/sequences/NN/clusters/NNNNNN.label (cluster as instance id, 0 = none)");
  cmd->add_option("--voxel-size", options->voxel_size, "Voxel edge in metres")
      ->check(CLI::Range(0.01, 10.0));
  cmd->add_option("--min-points", options->min_points,
                  "Smallest labelled instance that is scored (default 50)")
      ->check(CLI::PositiveNumber);
  addSchemaOption(cmd, options->schema_path);
  cmd->add_flag("--json", options->json,
                "Print one JSON object: clusters, ms_per_scan (one thread, ground + clusters), "
                "per_scan (points of each cluster, by id) and, with labels, thing_recall, "
                "over_segmented, under_segmented, per class");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addClusterCommand);

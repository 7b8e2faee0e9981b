// `lps ground`: ground points of a scan or a dataset (model/assist/GroundSegmentation.h), scored
// against the labels where they exist (Patchwork++ protocol, model/assist/GroundScore.h), and
// written as masks (raw 49 other-ground for ground, 0 for the rest) with --out.

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/lps/AssistInput.h"
#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "model/assist/GroundScore.h"
#include "model/assist/GroundSegmentation.h"
#include "model/io/LabelFile.h"

namespace lps::cli {
namespace {

constexpr uint32_t kGroundMaskClass = 49;  // other-ground

struct GroundOptions {
  std::string input;
  std::string sequences;
  std::string out;
  float sensor_height = 0.f;
  bool json = false;
};

struct GroundTotals {
  std::size_t scans = 0, points = 0, ground_points = 0, scored_scans = 0;
  double seconds = 0;
  GroundScore score;
};

Status processScan(const ScanEntry& entry, const GroundOptions& o,
                   const GroundSegmentationOptions& options, GroundTotals& totals) {
  auto scan = SemanticKittiDataset::loadScan(entry);
  if (!scan) return scan.error();
  const auto start = std::chrono::steady_clock::now();
  const GroundSegmentation ground = segmentGround(*scan, options);
  totals.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++totals.scans;
  totals.points += scan->size();
  totals.ground_points += ground.groundCount();
  if (entry.has_labels) {
    auto labels = SemanticKittiDataset::loadLabels(entry, scan->size());
    if (!labels) return labels.error();
    auto score = scoreGround(ground.is_ground, *labels);
    if (!score) return score.error();
    totals.score += *score;
    ++totals.scored_scans;
  }
  if (!o.out.empty()) {
    const std::string path = assistOutputPath(o.out, "ground", entry);
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    PanopticLabels mask(scan->size());
    for (std::size_t i = 0; i < mask.size(); ++i) {
      if (ground.is_ground[i]) mask.set(i, kGroundMaskClass, 0);
    }
    const Status written = writeLabelFile(path, mask);
    if (!written) return written;
  }
  return Status::ok();
}

int runGround(const GroundOptions& o) {
  auto scans = listAssistScans(o.input, o.sequences);
  if (!scans) return fail(scans.error());
  const GroundSegmentationOptions options =
      GroundSegmentationOptions().sensorHeight(o.sensor_height);
  GroundTotals t;
  for (const ScanEntry& entry : *scans) {
    const Status done = processScan(entry, o, options, t);
    if (!done) return fail(done.error());
  }
  const double ms_per_scan = t.scans ? 1000.0 * t.seconds / t.scans : 0.0;
  if (o.json) {
    nlohmann::json j;
    j["scans"] = t.scans;
    j["points"] = t.points;
    j["ground_points"] = t.ground_points;
    j["ms_per_scan"] = ms_per_scan;
    j["scored_scans"] = t.scored_scans;
    if (t.scored_scans > 0) {
      j["precision"] = t.score.precision();
      j["recall"] = t.score.recall();
      j["f1"] = t.score.f1();
      j["true_positives"] = t.score.true_positives;
      j["false_positives"] = t.score.false_positives;
      j["false_negatives"] = t.score.false_negatives;
      // Patchwork++'s evaluation script leaves unlabelled / outlier points out (GroundScore.h).
      j["unlabelled_false_positives"] = t.score.unlabelled_positives;
      j["precision_without_unlabelled"] = t.score.precisionWithoutUnlabelled();
      j["f1_without_unlabelled"] = t.score.f1WithoutUnlabelled();
    }
    std::cout << j.dump(2) << "\n";
    return kSuccess;
  }
  std::cout << t.scans << " scans, " << t.ground_points << " of " << t.points << " points ground, "
            << std::fixed << std::setprecision(2) << ms_per_scan << " ms per scan\n";
  if (t.scored_scans > 0) {
    std::cout << "against the labels of " << t.scored_scans << " scans: precision "
              << 100 * t.score.precision() << ", recall " << 100 * t.score.recall() << ", F1 "
              << 100 * t.score.f1() << "\n";
  }
  return kSuccess;
}

}  // namespace

void addGroundCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<GroundOptions>(
      app, run, "ground",
      "Ground points by region-wise plane fitting (Patchwork++-like), scored against labelled "
      "ground (road, parking, sidewalk, other-ground, terrain, lane-marking; vegetation unscored)",
      runGround);
  addAssistInputOptions(
      cmd, options->input, options->sequences, options->out,
      "Write OUT/sequences/NN/ground/NNNNNN.label (49 other-ground = ground, 0 = rest)");
  cmd->add_option("--sensor-height", options->sensor_height,
                  "Sensor height above the ground in metres (default: estimated per scan)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", options->json,
                "Print one JSON object: scans, ground_points, ms_per_scan (one thread, "
                "segmentation only) and, with labels, precision, recall, f1");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addGroundCommand);

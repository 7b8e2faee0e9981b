#include "inference/pseudo/PseudoGenerate.h"

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "inference/pseudo/ControlParameterTable.h"
#include "inference/pseudo/PseudoLabelGenerator.h"
#include "inference/pseudo/Sha256.h"
#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "model/io/SemanticKittiDataset.h"

namespace lps::inference {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A link at `link` to `target`, replacing an older one.
Status linkInto(const std::string& target, const fs::path& link) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(target, ec);
  if (ec) return badInput(target + ": " + ec.message());
  if (fs::is_symlink(link, ec) || fs::exists(link, ec)) fs::remove(link, ec);
  fs::create_symlink(absolute, link, ec);
  if (ec) return badInput(link.string() + ": cannot link to " + target + ": " + ec.message());
  return Status::ok();
}

void appendCandidateRows(std::ostringstream& csv, const std::string& frame,
                         const std::vector<PseudoLabelCandidate>& candidates,
                         const LabelSchema& schema) {
  for (const PseudoLabelCandidate& c : candidates) {
    csv << frame << "," << c.instance_id << "," << schema.rawName(c.raw_class) << "," << c.raw_class
        << "," << c.learning_class << "," << c.score << "," << c.points << "," << c.mean_confidence;
    for (int v : c.box_2d) csv << "," << v;
    for (float v : c.box_min) csv << "," << v;
    for (float v : c.box_max) csv << "," << v;
    csv << "," << candidateStatusName(c.status) << "\n";
  }
}

nlohmann::json countsJson(const PseudoLabelCounts& c) {
  return {{"scans", c.scans},
          {"points", c.points},
          {"points_labelled", c.points_labelled},
          {"points_unlabelled_by_network", c.points_unlabelled_by_network},
          {"points_dropped_below_softmax", c.points_below_softmax},
          {"points_dropped_in_small_instances", c.points_in_small_instances},
          {"instances_kept", c.instances_kept},
          {"instances_dropped_below_p_limit", c.instances_below_p_limit},
          {"instances_dropped_below_softmax", c.instances_below_softmax}};
}

}  // namespace

const std::vector<std::string>& candidateTableColumns() {
  static const std::vector<std::string> columns = {
      "scan",    "instance_id", "class",           "raw_class", "learning_class",
      "score",   "points",      "mean_confidence", "row_min",   "col_min",
      "row_max", "col_max",     "x_min",           "y_min",     "z_min",
      "x_max",   "y_max",       "z_max",           "status"};
  return columns;
}

Result<PseudoGenerateReport> generatePseudoLabels(const PseudoGenerateOptions& o,
                                                  const LabelSchema& schema,
                                                  const GenerateProgress& progress) {
  const auto start = Clock::now();
  if (o.out.empty()) return badInput("pseudo generate: --out is required");
  auto dataset = SemanticKittiDataset::open(o.dataset, o.sequences);
  if (!dataset) return dataset.error();
  PseudoGenerateReport report;
  auto hash = sha256OfFile(o.model);
  if (!hash) return hash.error();
  report.model_sha256 = *hash;
  auto generator = PseudoLabelGenerator::load(o.model, schema, o.threads, o.knn);
  if (!generator) return generator.error();

  const std::size_t total = dataset->scanCount();
  std::size_t done = 0;
  std::error_code ec;
  for (const SequenceInfo& seq : dataset->sequences()) {
    const fs::path folder = fs::path(o.out) / "sequences" / seq.name;
    fs::create_directories(folder / "velodyne", ec);
    if (!ec) fs::create_directories(folder / "labels", ec);
    if (ec) return badInput(folder.string() + ": cannot create: " + ec.message());
    if (!seq.poses_path.empty()) {
      if (auto s = linkInto(seq.poses_path, folder / "poses.txt"); !s) return s.error();
    }
    if (!seq.calib_path.empty()) {
      if (auto s = linkInto(seq.calib_path, folder / "calib.txt"); !s) return s.error();
    }
    SequencePseudoLabels seq_report;
    seq_report.name = seq.name;
    std::ostringstream csv;
    csv << std::setprecision(9);
    for (std::size_t i = 0; i < candidateTableColumns().size(); ++i) {
      csv << (i ? "," : "") << candidateTableColumns()[i];
    }
    csv << "\n";
    for (const ScanEntry& entry : seq.scans) {
      auto scan = SemanticKittiDataset::loadScan(entry);
      if (!scan) return scan.error();
      auto cached = generator->prepare(*scan);
      if (!cached) return cached.error();
      const Prediction prediction = cached->predict(o.controls);
      RegularisationInput in;
      in.scan = &cached->scan();
      in.labels = &prediction.labels;
      in.confidence = &prediction.confidence;
      in.instances = &prediction.instances;
      in.pixel_of_point = &cached->pixelOfPoint();
      in.image_width = cached->imageWidth();
      const RegularisedLabels regularised =
          regularisePseudoLabels(in, o.controls.softmax_threshold, o.p_limit);
      const fs::path label_path = folder / "labels" / (entry.frame + ".label");
      if (auto s = writeLabelFile(label_path.string(), regularised.labels); !s) return s.error();
      const fs::path scan_link = folder / "velodyne" / fs::path(entry.scan_path).filename();
      if (auto s = linkInto(entry.scan_path, scan_link); !s) return s.error();
      appendCandidateRows(csv, entry.frame, regularised.candidates, schema);
      seq_report.counts.add(regularised.counts);
      if (progress) progress(++done, total);
    }
    seq_report.candidates_path = (folder / "candidates.csv").string();
    const std::string table = csv.str();
    if (auto s = writeFileAtomically(seq_report.candidates_path, table.data(), table.size()); !s) {
      return s.error();
    }
    report.counts.add(seq_report.counts);
    report.sequences.push_back(seq_report);
  }

  nlohmann::json params;
  for (const auto& field : controlParameterFields()) {
    if (field.integer) {
      params[field.name] = static_cast<int64_t>(field.get(o.controls));
    } else {
      params[field.name] = field.get(o.controls);
    }
  }
  nlohmann::json sequences = nlohmann::json::object();
  for (const SequencePseudoLabels& s : report.sequences) {
    sequences[s.name] = {{"candidates", fs::path(s.candidates_path).lexically_relative(o.out)},
                         {"counts", countsJson(s.counts)}};
  }
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const nlohmann::json manifest = {{"generator", "lps pseudo generate"},
                                   {"model", o.model},
                                   {"model_sha256", report.model_sha256},
                                   {"params_file", o.params_path},
                                   {"params", params},
                                   {"p_limit", o.p_limit},
                                   {"knn",
                                    {{"window", o.knn.window},
                                     {"k", o.knn.k},
                                     {"sigma", o.knn.sigma},
                                     {"cutoff", o.knn.cutoff}}},
                                   {"source_dataset", o.dataset},
                                   {"schema", schema.name()},
                                   {"counts", countsJson(report.counts)},
                                   {"sequences", sequences},
                                   {"seconds", report.seconds}};
  report.manifest_path = (fs::path(o.out) / "manifest.json").string();
  const std::string text = manifest.dump(2) + "\n";
  if (auto s = writeFileAtomically(report.manifest_path, text.data(), text.size()); !s) {
    return s.error();
  }
  return report;
}

}  // namespace lps::inference

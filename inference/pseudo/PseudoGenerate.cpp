#include "inference/pseudo/PseudoGenerate.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "inference/pseudo/ControlParameterTable.h"
#include "inference/pseudo/PseudoLabelGenerator.h"
#include "inference/pseudo/Sha256.h"
#include "model/assist/GroundConsistency.h"
#include "model/assist/GroundSegmentation.h"
#include "model/curation/PointConfidenceFile.h"
#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/jobs/OutputCompleteness.h"

namespace lps::inference {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A link at `link` to `target`. Shards of one job make the same links at the same time, so a
// link that is already right is kept and a new one is renamed into place (atomic).
Status linkInto(const std::string& target, const fs::path& link) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(target, ec);
  if (ec) return badInput(target + ": " + ec.message());
  if (fs::is_symlink(link, ec) && fs::read_symlink(link, ec) == absolute && !ec) {
    return Status::ok();
  }
  fs::path temporary = link;
  temporary += ".link-" + std::to_string(::getpid());
  fs::remove(temporary, ec);
  fs::create_symlink(absolute, temporary, ec);
  if (!ec) fs::rename(temporary, link, ec);
  if (ec) {
    fs::remove(temporary, ec);
    return badInput(link.string() + ": cannot link to " + target + ": " + ec.message());
  }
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
          {"points_dropped_off_their_ground", c.points_off_their_ground},
          {"instances_kept", c.instances_kept},
          {"instances_dropped_below_p_limit", c.instances_below_p_limit},
          {"instances_dropped_below_softmax", c.instances_below_softmax}};
}

// The counts as they follow "# counts" in a per-scan file.
std::vector<int64_t*> countFields(PseudoLabelCounts& c) {
  return {&c.scans,
          &c.points,
          &c.points_labelled,
          &c.points_unlabelled_by_network,
          &c.points_below_softmax,
          &c.points_in_small_instances,
          &c.points_off_their_ground,
          &c.instances_kept,
          &c.instances_below_p_limit,
          &c.instances_below_softmax};
}

constexpr const char* kScanFileMagic = "# lps-pseudo-scan 2 ";

std::string scanFileText(const std::string& key, const std::string& frame,
                         const RegularisedLabels& regularised, const LabelSchema& schema) {
  std::ostringstream text;
  text << kScanFileMagic << key << "\n# counts";
  PseudoLabelCounts counts = regularised.counts;
  for (const int64_t* v : countFields(counts)) text << " " << *v;
  text << "\n";
  std::ostringstream rows;
  rows << std::setprecision(9);
  appendCandidateRows(rows, frame, regularised.candidates, schema);
  text << rows.str();
  return text.str();
}

// One scan's finished part: its candidate rows and counts.
struct ScanPart {
  PseudoLabelCounts counts;
  std::string rows;
};

// The per-scan file's part when the file is ours, of these settings; nullopt otherwise.
std::optional<ScanPart> readScanFile(const fs::path& path, const std::string& key) {
  auto text = readWholeFile(path.string());
  if (!text) return std::nullopt;
  const std::string first = std::string(kScanFileMagic) + key + "\n";
  if (text->compare(0, first.size(), first) != 0) return std::nullopt;
  const std::size_t counts_end = text->find('\n', first.size());
  if (counts_end == std::string::npos) return std::nullopt;
  std::istringstream line(text->substr(first.size(), counts_end - first.size()));
  std::string word;
  line >> word;
  if (word != "#") return std::nullopt;
  line >> word;
  if (word != "counts") return std::nullopt;
  ScanPart part;
  for (int64_t* v : countFields(part.counts)) {
    if (!(line >> *v)) return std::nullopt;
  }
  if (line >> word) return std::nullopt;
  part.rows = text->substr(counts_end + 1);
  return part;
}

struct ScanFiles {
  fs::path labels, network_labels, confidence, scan_file;
};

ScanFiles filesOf(const fs::path& folder, const std::string& frame) {
  return {folder / "labels" / (frame + ".label"), folder / "network_labels" / (frame + ".label"),
          folder / "confidence" / (frame + ".conf"), folder / "scan_candidates" / (frame + ".csv")};
}

// The scan's part when all its files are there, whole and of these settings. The point count
// comes from the scan's size where the format allows it (no scan read), else from the part.
std::optional<ScanPart> completePart(const fs::path& folder, const ScanEntry& entry,
                                     const std::string& key) {
  const ScanFiles files = filesOf(folder, entry.frame);
  std::optional<ScanPart> part = readScanFile(files.scan_file, key);
  if (!part || part->counts.scans != 1 || part->counts.points < 0) return std::nullopt;
  std::size_t points = static_cast<std::size_t>(part->counts.points);
  if (auto from_size = scanPointCountFromSize(entry.scan_path); from_size && *from_size != points) {
    return std::nullopt;
  }
  const bool whole = labelFileComplete(files.labels.string(), points) &&
                     labelFileComplete(files.network_labels.string(), points) &&
                     fileHasSize(files.confidence.string(), sizeof(float) * points);
  if (!whole) return std::nullopt;
  return part;
}

nlohmann::json paramsJson(const ControlParameters& controls) {
  nlohmann::json params;
  for (const auto& field : controlParameterFields()) {
    if (field.integer) {
      params[field.name] = static_cast<int64_t>(field.get(controls));
    } else {
      params[field.name] = field.get(controls);
    }
  }
  return params;
}

nlohmann::json knnJson(const KnnBackProjectionOptions& knn) {
  return {{"window", knn.window}, {"k", knn.k}, {"sigma", knn.sigma}, {"cutoff", knn.cutoff}};
}

std::string candidateTableHeader() {
  std::string header;
  for (std::size_t i = 0; i < candidateTableColumns().size(); ++i) {
    header += (i ? "," : "") + candidateTableColumns()[i];
  }
  return header + "\n";
}

}  // namespace

std::string pseudoSettingsKey(const PseudoGenerateOptions& o, const std::string& model_sha256,
                              const LabelSchema& schema) {
  const nlohmann::json settings = {{"model_sha256", model_sha256},
                                   {"params", paramsJson(o.controls)},
                                   {"p_limit", o.p_limit},
                                   {"knn", knnJson(o.knn)},
                                   {"schema", schema.name()}};
  nlohmann::json keyed = settings;
  if (o.ground_consistent) keyed["ground_consistent"] = true;  // older sets keep their key
  return sha256Hex(keyed.dump());
}

const std::vector<std::string>& candidateTableColumns() {
  static const std::vector<std::string> columns = {
      "scan",    "instance_id", "class",           "raw_class", "learning_class",
      "score",   "points",      "mean_confidence", "row_min",   "col_min",
      "row_max", "col_max",     "x_min",           "y_min",     "z_min",
      "x_max",   "y_max",       "z_max",           "status"};
  return columns;
}

namespace {

Status createFolders(const fs::path& folder, const SequenceInfo& seq) {
  std::error_code ec;
  for (const char* sub :
       {"velodyne", "labels", "network_labels", "confidence", "scan_candidates"}) {
    fs::create_directories(folder / sub, ec);
    if (ec) return badInput((folder / sub).string() + ": cannot create: " + ec.message());
  }
  if (!seq.poses_path.empty()) {
    if (auto s = linkInto(seq.poses_path, folder / "poses.txt"); !s) return s;
  }
  if (!seq.calib_path.empty()) {
    if (auto s = linkInto(seq.calib_path, folder / "calib.txt"); !s) return s;
  }
  return Status::ok();
}

// Labels one scan and writes its files, the per-scan file last (it marks the scan complete).
Status labelScan(const PseudoLabelGenerator& generator, const PseudoGenerateOptions& o,
                 const LabelSchema& schema, const std::string& key, const fs::path& folder,
                 const ScanEntry& entry, PseudoLabelCounts& counts) {
  auto scan = SemanticKittiDataset::loadScan(entry);
  if (!scan) return scan.error();
  auto cached = generator.prepare(*scan);
  if (!cached) return cached.error();
  const Prediction prediction = cached->predict(o.controls);
  RegularisationInput in;
  in.scan = &cached->scan();
  in.labels = &prediction.labels;
  in.confidence = &prediction.confidence;
  in.instances = &prediction.instances;
  in.pixel_of_point = &cached->pixelOfPoint();
  in.image_width = cached->imageWidth();
  RegularisedLabels regularised =
      regularisePseudoLabels(in, o.controls.softmax_threshold, o.p_limit);
  if (o.ground_consistent) {
    const GroundSegmentation ground = segmentGround(cached->scan());
    auto dropped = dropGroundInconsistentLabels(regularised.labels, ground.is_ground);
    if (!dropped) return dropped.error();
    const auto count = static_cast<int64_t>(*dropped);
    regularised.counts.points_off_their_ground += count;
    regularised.counts.points_labelled -= count;
  }
  const ScanFiles files = filesOf(folder, entry.frame);
  if (auto s = writeLabelFile(files.labels.string(), regularised.labels); !s) return s;
  // The network's own labels and per-point confidence, so that curation can move the
  // thresholds afterwards (loosening them too).
  if (auto s = writeLabelFile(files.network_labels.string(), prediction.labels); !s) return s;
  if (auto s = writePointConfidenceFile(files.confidence.string(), prediction.confidence); !s) {
    return s;
  }
  const fs::path scan_link = folder / "velodyne" / fs::path(entry.scan_path).filename();
  if (auto s = linkInto(entry.scan_path, scan_link); !s) return s;
  const std::string text = scanFileText(key, entry.frame, regularised, schema);
  if (auto s = writeFileAtomically(files.scan_file.string(), text.data(), text.size()); !s) {
    return s;
  }
  counts.add(regularised.counts);
  return Status::ok();
}

// candidates.csv of every sequence and manifest.json from the per-scan files, when all scans
// are complete; otherwise only counts the missing ones.
Status assemble(const PseudoGenerateOptions& o, const LabelSchema& schema,
                const SemanticKittiDataset& dataset, const std::string& key,
                PseudoGenerateReport& report) {
  std::vector<std::string> tables;
  std::vector<SequencePseudoLabels> sequences;
  PseudoLabelCounts all;
  report.scans_missing = 0;
  for (const SequenceInfo& seq : dataset.sequences()) {
    const fs::path folder = fs::path(o.out) / "sequences" / seq.name;
    SequencePseudoLabels seq_report;
    seq_report.name = seq.name;
    seq_report.candidates_path = (folder / "candidates.csv").string();
    std::string table = candidateTableHeader();
    for (const ScanEntry& entry : seq.scans) {
      const std::optional<ScanPart> part = completePart(folder, entry, key);
      if (!part) {
        ++report.scans_missing;
        continue;
      }
      table += part->rows;
      seq_report.counts.add(part->counts);
    }
    all.add(seq_report.counts);
    tables.push_back(std::move(table));
    sequences.push_back(std::move(seq_report));
  }
  if (report.scans_missing > 0) return Status::ok();
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    const std::string& path = sequences[i].candidates_path;
    if (auto s = writeFileAtomically(path, tables[i].data(), tables[i].size()); !s) return s;
  }
  nlohmann::json per_sequence = nlohmann::json::object();
  for (const SequencePseudoLabels& s : sequences) {
    per_sequence[s.name] = {{"candidates", fs::path(s.candidates_path).lexically_relative(o.out)},
                            {"counts", countsJson(s.counts)}};
  }
  report.sequences = std::move(sequences);
  report.counts = all;
  const nlohmann::json manifest = {{"generator", "lps pseudo generate"},
                                   {"model", o.model},
                                   {"model_sha256", report.model_sha256},
                                   {"params_file", o.params_path},
                                   {"params", paramsJson(o.controls)},
                                   {"p_limit", o.p_limit},
                                   {"ground_consistent", o.ground_consistent},
                                   {"knn", knnJson(o.knn)},
                                   {"source_dataset", o.dataset},
                                   {"schema", schema.name()},
                                   {"counts", countsJson(report.counts)},
                                   {"network_labels", "sequences/NN/network_labels"},
                                   {"point_confidence", "sequences/NN/confidence"},
                                   {"scan_candidates", "sequences/NN/scan_candidates"},
                                   {"sequences", per_sequence},
                                   {"seconds", report.seconds}};
  const std::string path = (fs::path(o.out) / "manifest.json").string();
  const std::string text = manifest.dump(2) + "\n";
  if (auto s = writeFileAtomically(path, text.data(), text.size()); !s) return s;
  report.manifest_path = path;
  return Status::ok();
}

}  // namespace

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
  const std::string key = pseudoSettingsKey(o, report.model_sha256, schema);
  report.scans_in_list = dataset->scanCount();

  if (o.label) {
    auto generator = PseudoLabelGenerator::load(o.model, schema, o.threads, o.knn);
    if (!generator) return generator.error();
    const std::size_t total = shardPositions(report.scans_in_list, o.shard).size();
    std::size_t position = 0, done = 0;  // position in the sorted list of every scan
    for (const SequenceInfo& seq : dataset->sequences()) {
      const fs::path folder = fs::path(o.out) / "sequences" / seq.name;
      if (auto s = createFolders(folder, seq); !s) return s.error();
      for (const ScanEntry& entry : seq.scans) {
        if (!o.shard.owns(position++)) continue;
        if (!o.force && completePart(folder, entry, key)) {
          ++report.scans_skipped;
        } else {
          if (auto s = labelScan(*generator, o, schema, key, folder, entry, report.counts); !s) {
            return s.error();
          }
          ++report.scans_labelled;
        }
        if (progress) progress(++done, total);
      }
    }
  }
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (o.merge || !o.label) {
    if (auto s = assemble(o, schema, *dataset, key, report); !s) return s.error();
  }
  return report;
}

}  // namespace lps::inference

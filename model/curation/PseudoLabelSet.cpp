#include "model/curation/PseudoLabelSet.h"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "model/curation/PointConfidenceFile.h"
#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "model/io/SemanticKittiDataset.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

std::string ifExists(const fs::path& path) { return fs::exists(path) ? path.string() : ""; }

}  // namespace

Result<PseudoLabelSet> PseudoLabelSet::open(const std::string& root) {
  PseudoLabelSet set;
  set.root_ = root;
  const std::string manifest_path = (fs::path(root) / "manifest.json").string();
  auto text = readWholeFile(manifest_path);
  if (!text) return text.error();
  try {
    const nlohmann::json m = nlohmann::json::parse(*text);
    set.model_ = m.value("model", "");
    set.model_sha256_ = m.value("model_sha256", "");
    set.source_dataset_ = m.value("source_dataset", "");
    // A count: a negative or fractional value (which the JSON library would wrap or cast
    // out of range) is a damaged manifest.
    if (m.contains("p_limit") && !m["p_limit"].is_number_unsigned()) {
      return badInput(manifest_path + ": p_limit is not a whole number of points");
    }
    set.generation_.p_limit = m.value("p_limit", std::size_t{0});
    if (m.contains("params")) {
      set.generation_.softmax_threshold = m["params"].value("softmax_threshold", 0.0);
    }
  } catch (const nlohmann::json::exception& e) {
    return badInput(manifest_path + ": not a pseudo-label manifest: " + e.what());
  }

  auto dataset = SemanticKittiDataset::open(root, {});
  if (!dataset) return dataset.error();
  for (const SequenceInfo& seq : dataset->sequences()) {
    set.sequences_.push_back({seq.name, seq.poses_path, seq.calib_path});
    const fs::path folder(seq.folder);
    std::map<std::string, std::vector<PseudoCandidate>> by_frame;
    const fs::path table = folder / "candidates.csv";
    if (fs::exists(table)) {
      auto rows = readCandidateTable(table.string());
      if (!rows) return rows.error();
      for (PseudoCandidate& c : *rows) by_frame[c.frame].push_back(std::move(c));
    }
    for (const ScanEntry& entry : seq.scans) {
      if (!entry.has_labels) {
        return badInput(entry.label_path +
                        ": missing; every scan of a pseudo-label set has labels");
      }
      PseudoLabelScan scan;
      scan.sequence = seq.name;
      scan.frame = entry.frame;
      scan.scan_path = entry.scan_path;
      scan.labels_path = entry.label_path;
      scan.network_labels_path = ifExists(folder / "network_labels" / (entry.frame + ".label"));
      scan.confidence_path = ifExists(folder / "confidence" / (entry.frame + ".conf"));
      scan.candidates = std::move(by_frame[entry.frame]);
      set.scans_.push_back(std::move(scan));
    }
  }
  return set;
}

bool PseudoLabelSet::keepsNetworkOutput() const {
  for (const PseudoLabelScan& s : scans_) {
    if (s.network_labels_path.empty() || s.confidence_path.empty()) return false;
  }
  return !scans_.empty();
}

Result<PseudoScanInputs> PseudoLabelSet::loadInputs(std::size_t index) const {
  if (index >= scans_.size()) return badInput(root_ + ": no scan " + std::to_string(index));
  const PseudoLabelScan& scan = scans_[index];
  PseudoScanInputs in;
  auto labels =
      readLabelFile(scan.network_labels_path.empty() ? scan.labels_path : scan.network_labels_path);
  if (!labels) return labels.error();
  in.network = std::move(labels.value());
  if (!scan.confidence_path.empty()) {
    auto confidence = readPointConfidenceFile(scan.confidence_path, in.network.size());
    if (!confidence) return confidence.error();
    in.confidence = std::move(confidence.value());
  }
  return in;
}

}  // namespace lps

#include "model/viewing/ScanCatalogue.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace lps {

Result<ScanCatalogue> ScanCatalogue::open(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return openDataset(path);
  if (fs::is_regular_file(path, ec)) return openSingleScan(path);
  return badInput(path + ": no such file or folder");
}

Result<ScanCatalogue> ScanCatalogue::openDataset(const std::string& root) {
  Result<SemanticKittiDataset> dataset = SemanticKittiDataset::open(root);
  if (!dataset) return dataset.error();
  ScanCatalogue catalogue;
  catalogue.path_ = root;
  catalogue.is_dataset_ = true;
  catalogue.entries_ = dataset->allScans();
  for (const ScanEntry& e : catalogue.entries_) {
    catalogue.states_.push_back(ScanState{e.has_labels});
  }
  return catalogue;
}

namespace {

// "000000.pcd.bin" -> "000000": nuScenes files carry a double suffix.
std::string scanStem(const fs::path& file) {
  std::string name = file.filename().string();
  for (const std::string suffix : {".pcd.bin", ".bin", ".pcd"}) {
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      return name.substr(0, name.size() - suffix.size());
    }
  }
  return file.stem().string();
}

}  // namespace

Result<ScanCatalogue> ScanCatalogue::openSingleScan(const std::string& scan_path) {
  std::error_code ec;
  if (!fs::is_regular_file(scan_path, ec)) return badInput(scan_path + ": no such scan file");
  const fs::path file(scan_path);
  const std::string stem = scanStem(file);
  ScanEntry entry;
  entry.frame = stem;
  entry.scan_path = scan_path;
  const fs::path folder = file.parent_path();
  const fs::path candidates[] = {folder.parent_path() / "labels" / (stem + ".label"),
                                 folder / (stem + ".label")};
  for (const fs::path& label : candidates) {
    if (fs::is_regular_file(label, ec)) {
      entry.label_path = label.string();
      entry.has_labels = true;
      break;
    }
  }
  if (!entry.has_labels) entry.label_path = candidates[0].string();
  // A scan inside sequences/NN/velodyne keeps its sequence name.
  if (folder.filename() == "velodyne") entry.sequence = folder.parent_path().filename().string();
  ScanCatalogue catalogue;
  catalogue.path_ = scan_path;
  catalogue.entries_.push_back(entry);
  catalogue.states_.push_back(ScanState{entry.has_labels});
  return catalogue;
}

std::vector<std::string> ScanCatalogue::sequenceNames() const {
  std::vector<std::string> names;
  for (const ScanEntry& e : entries_) {
    if (names.empty() || names.back() != e.sequence) names.push_back(e.sequence);
  }
  return names;
}

std::string ScanCatalogue::displayName(std::size_t index) const {
  const ScanEntry& e = entries_[index];
  return e.sequence.empty() ? e.frame : e.sequence + "/" + e.frame;
}

std::size_t ScanCatalogue::find(const std::string& sequence, const std::string& frame) const {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].sequence == sequence && entries_[i].frame == frame) return i;
  }
  return entries_.size();
}

}  // namespace lps

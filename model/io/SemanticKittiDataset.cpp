#include "model/io/SemanticKittiDataset.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"

namespace lps {
namespace fs = std::filesystem;
namespace {

bool isScanFile(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext == ".bin" || ext == ".pcd";
}

// ".../000000.pcd.bin" -> "000000"
std::string frameName(const fs::path& p) {
  std::string name = p.filename().string();
  return name.substr(0, name.find('.'));
}

SequenceInfo scanSequenceFolder(const std::string& name, const fs::path& folder) {
  SequenceInfo seq;
  seq.name = name;
  seq.folder = folder.string();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder / "velodyne", ec)) {
    if (!entry.is_regular_file() || !isScanFile(entry.path())) continue;
    ScanEntry s;
    s.sequence = name;
    s.frame = frameName(entry.path());
    s.scan_path = entry.path().string();
    s.label_path = (folder / "labels" / (s.frame + ".label")).string();
    s.has_labels = fs::exists(s.label_path);
    seq.scans.push_back(std::move(s));
  }
  std::sort(seq.scans.begin(), seq.scans.end(),
            [](const ScanEntry& a, const ScanEntry& b) { return a.frame < b.frame; });
  if (fs::exists(folder / "poses.txt")) seq.poses_path = (folder / "poses.txt").string();
  if (fs::exists(folder / "calib.txt")) seq.calib_path = (folder / "calib.txt").string();
  return seq;
}

}  // namespace

std::vector<std::string> parseSequenceList(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    item.erase(std::remove_if(item.begin(), item.end(), ::isspace), item.end());
    if (item.empty()) continue;
    const bool numeric = std::all_of(item.begin(), item.end(), ::isdigit);
    if (numeric && item.size() < 2) item = std::string(2 - item.size(), '0') + item;
    out.push_back(item);
  }
  return out;
}

Result<SemanticKittiDataset> SemanticKittiDataset::open(
    const std::string& root, const std::vector<std::string>& only_sequences) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return badInput(root + ": no such folder");
  SemanticKittiDataset ds;
  ds.root_ = root;
  const fs::path base(root);
  if (fs::is_directory(base / "velodyne")) {
    ds.sequences_.push_back(scanSequenceFolder(base.filename().string(), base));
  } else if (fs::is_directory(base / "sequences")) {
    for (const auto& entry : fs::directory_iterator(base / "sequences", ec)) {
      if (!entry.is_directory() || !fs::is_directory(entry.path() / "velodyne")) continue;
      const std::string name = entry.path().filename().string();
      if (!only_sequences.empty() &&
          std::find(only_sequences.begin(), only_sequences.end(), name) == only_sequences.end()) {
        continue;
      }
      ds.sequences_.push_back(scanSequenceFolder(name, entry.path()));
    }
    std::sort(ds.sequences_.begin(), ds.sequences_.end(),
              [](const SequenceInfo& a, const SequenceInfo& b) { return a.name < b.name; });
  } else {
    return badInput(root +
                    ": not a SemanticKITTI dataset (expected sequences/NN/velodyne/ or "
                    "velodyne/ inside it)");
  }
  for (const std::string& wanted : only_sequences) {
    if (!ds.sequence(wanted)) {
      return badInput(root + ": sequence " + wanted + " not found under sequences/");
    }
  }
  if (ds.scanCount() == 0) return badInput(root + ": no .bin scans found in velodyne/");
  return ds;
}

const SequenceInfo* SemanticKittiDataset::sequence(const std::string& name) const {
  for (const auto& s : sequences_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::vector<ScanEntry> SemanticKittiDataset::allScans() const {
  std::vector<ScanEntry> out;
  for (const auto& s : sequences_) out.insert(out.end(), s.scans.begin(), s.scans.end());
  return out;
}

std::size_t SemanticKittiDataset::scanCount() const {
  std::size_t n = 0;
  for (const auto& s : sequences_) n += s.scans.size();
  return n;
}

Result<Scan> SemanticKittiDataset::loadScan(const ScanEntry& entry) {
  return readPointCloud(entry.scan_path);
}

Result<PanopticLabels> SemanticKittiDataset::loadLabels(const ScanEntry& entry,
                                                        std::size_t point_count) {
  if (!entry.has_labels && !fs::exists(entry.label_path)) {
    return badInput(entry.label_path + ": no such label file");
  }
  return readLabelFile(entry.label_path, point_count);
}

Result<Poses> SemanticKittiDataset::lidarPoses(const std::string& name) const {
  const SequenceInfo* seq = sequence(name);
  if (!seq) return badInput("sequence " + name + " not in dataset " + root_);
  if (seq->poses_path.empty()) return badInput(seq->folder + ": no poses.txt");
  auto poses = readPoses(seq->poses_path);
  if (!poses) return poses.error();
  if (poses->size() < seq->scans.size()) {
    return badInput(seq->poses_path + ": " + std::to_string(poses->size()) + " poses for " +
                    std::to_string(seq->scans.size()) + " scans");
  }
  Eigen::Matrix4d tr = Eigen::Matrix4d::Identity();
  if (!seq->calib_path.empty()) {
    auto calib = readVeloToCamera(seq->calib_path);
    if (!calib) return calib.error();
    tr = *calib;
  }
  return cameraPosesToLidar(*poses, tr);
}

}  // namespace lps

#pragma once
// A dataset in SemanticKITTI layout: DATASET/sequences/NN/{velodyne,labels}, optional
// poses.txt and calib.txt. Scans are listed up front and decoded only when asked for.

#include <optional>
#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/io/SensorPoses.h"

namespace lps {

struct ScanEntry {
  std::string sequence;    // "00"
  std::string frame;       // "000000"
  std::string scan_path;   // .../velodyne/000000.bin
  std::string label_path;  // .../labels/000000.label (may not exist)
  bool has_labels = false;
};

struct SequenceInfo {
  std::string name;
  std::string folder;
  std::vector<ScanEntry> scans;
  std::string poses_path;  // empty when absent
  std::string calib_path;  // empty when absent
};

class SemanticKittiDataset {
 public:
  // `root` is DATASET (with sequences/) or one sequence folder (with velodyne/).
  // `only_sequences` empty = all. Fails when nothing is found.
  static Result<SemanticKittiDataset> open(const std::string& root,
                                           const std::vector<std::string>& only_sequences = {});

  const std::string& root() const { return root_; }
  const std::vector<SequenceInfo>& sequences() const { return sequences_; }
  const SequenceInfo* sequence(const std::string& name) const;
  // All scans of all sequences, in sequence then frame order.
  std::vector<ScanEntry> allScans() const;
  std::size_t scanCount() const;

  static Result<Scan> loadScan(const ScanEntry& entry);
  // Labels checked against the scan's point count.
  static Result<PanopticLabels> loadLabels(const ScanEntry& entry, std::size_t point_count);
  // LiDAR poses of a sequence (camera poses converted with calib's Tr), or an error when
  // poses.txt is missing or malformed or has fewer lines than there are scans.
  Result<Poses> lidarPoses(const std::string& sequence) const;

 private:
  std::string root_;
  std::vector<SequenceInfo> sequences_;
};

// "0,1,08" -> {"00", "01", "08"}: sequence names are two digits in SemanticKITTI.
std::vector<std::string> parseSequenceList(const std::string& list);

}  // namespace lps

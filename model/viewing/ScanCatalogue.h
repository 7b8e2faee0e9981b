#pragma once
// The scans a viewer session can step through, with the state of each (ScanState): a whole
// SemanticKITTI dataset or one scan file opened on its own.

#include <cstddef>
#include <string>
#include <vector>

#include "model/core/Result.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/viewing/ScanState.h"

namespace lps {

class ScanCatalogue {
 public:
  // A folder is opened as a dataset (DATASET/ or one sequence folder), a file as a single scan.
  static Result<ScanCatalogue> open(const std::string& path);
  static Result<ScanCatalogue> openDataset(const std::string& root);
  // Labels are looked for in ../labels/STEM.label, then beside the scan as STEM.label.
  static Result<ScanCatalogue> openSingleScan(const std::string& scan_path);

  const std::string& path() const { return path_; }
  bool isDataset() const { return is_dataset_; }
  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  const ScanEntry& entry(std::size_t index) const { return entries_[index]; }
  const std::vector<ScanEntry>& entries() const { return entries_; }
  const ScanState& state(std::size_t index) const { return states_[index]; }
  void setState(std::size_t index, const ScanState& state) { states_[index] = state; }
  std::vector<std::string> sequenceNames() const;
  // "00/000001" style name of a scan.
  std::string displayName(std::size_t index) const;
  // Index of (sequence, frame), or size() when absent.
  std::size_t find(const std::string& sequence, const std::string& frame) const;

 private:
  std::string path_;
  bool is_dataset_ = false;
  std::vector<ScanEntry> entries_;
  std::vector<ScanState> states_;
};

}  // namespace lps

#pragma once
// A pseudo-label set as `lps pseudo generate` writes it: OUT/manifest.json, and per sequence
// velodyne/ (links to the source scans), labels/ (regularised labels), candidates.csv, and, from
// the generator that keeps them, network_labels/ (labels before regularisation) and
// confidence/ (per-point softmax maximum, PointConfidenceFile). Without those two folders the
// thresholds can only be tightened: the written labels already lost what generate dropped. The
// network labels come out of the fusion, which voids pixels below the generator's softmax
// threshold: generate with the default threshold 0 to keep every choice open for curation.

#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/curation/CandidateTable.h"
#include "model/curation/ScanCuration.h"

namespace lps {

struct PseudoLabelScan {
  std::string sequence;  // "08"
  std::string frame;     // "000000"
  std::string scan_path;
  std::string labels_path;
  std::string network_labels_path;  // empty when the set has none
  std::string confidence_path;      // empty when the set has none
  std::vector<PseudoCandidate> candidates;
  std::string key() const { return sequence + "/" + frame; }
};

struct PseudoLabelSequence {
  std::string name;
  std::string poses_path;  // empty when absent
  std::string calib_path;  // empty when absent
};

// What the scan curation starts from.
struct PseudoScanInputs {
  PanopticLabels network;
  std::vector<float> confidence;  // empty without a confidence file
};

class PseudoLabelSet {
 public:
  static Result<PseudoLabelSet> open(const std::string& root);

  const std::string& root() const { return root_; }
  const std::vector<PseudoLabelScan>& scans() const { return scans_; }
  const std::vector<PseudoLabelSequence>& sequences() const { return sequences_; }
  // The thresholds the generator used (score 0: it applies no score cut of its own).
  const CurationThresholds& generationThresholds() const { return generation_; }
  const std::string& model() const { return model_; }
  const std::string& modelSha256() const { return model_sha256_; }
  const std::string& sourceDataset() const { return source_dataset_; }
  // True when every scan has network labels and confidence, so any threshold can be previewed.
  bool keepsNetworkOutput() const;

  // Network labels and confidence of a scan, falling back to the written labels.
  Result<PseudoScanInputs> loadInputs(std::size_t index) const;

 private:
  std::string root_;
  std::vector<PseudoLabelScan> scans_;
  std::vector<PseudoLabelSequence> sequences_;
  CurationThresholds generation_;
  std::string model_, model_sha256_, source_dataset_;
};

}  // namespace lps

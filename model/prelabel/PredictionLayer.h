#pragma once
// The predictions made in this session, per scan of the open dataset (catalogue index). They
// stay beside the labels: the views can show and compare them, and accepting copies them into
// the annotation document.

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "model/prelabel/ScanPrediction.h"

namespace lps {

using ScanPredictionPtr = std::shared_ptr<const ScanPrediction>;

// Used from one thread (the UI's): ranking caches per-scan figures.
class PredictionLayer {
 public:
  void set(std::size_t scan, ScanPredictionPtr prediction);
  // Null when the scan has no prediction.
  ScanPredictionPtr find(std::size_t scan) const;
  bool contains(std::size_t scan) const { return scans_.count(scan) != 0; }
  std::size_t size() const { return scans_.size(); }
  bool empty() const { return scans_.empty(); }
  void clear() { scans_.clear(); }
  std::vector<std::size_t> scans() const;  // ascending

  // The scan's uncertainty at `threshold`; a scan not in the layer counts as certain.
  PredictionUncertainty uncertainty(std::size_t scan, float threshold) const;
  // Predicted scans ordered from the most to the least uncertain: larger share of points below
  // `threshold` first, then lower mean confidence, then scan index.
  std::vector<std::size_t> byUncertainty(float threshold) const;
  // The scan after `current` in that order (the first when `current` is not predicted or is the
  // last), so that repeated use walks every predicted scan; none when nothing is predicted.
  std::optional<std::size_t> nextUncertain(std::optional<std::size_t> current,
                                           float threshold) const;

 private:
  struct Entry {
    ScanPredictionPtr prediction;
    // Ranking reuses the figures while the threshold stays (Ctrl+U over a long sequence).
    mutable float ranked_threshold = -1.f;
    mutable PredictionUncertainty uncertainty;
  };
  const PredictionUncertainty& uncertaintyAt(const Entry& entry, float threshold) const;

  std::map<std::size_t, Entry> scans_;
};

}  // namespace lps

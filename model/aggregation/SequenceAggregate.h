#pragma once
// The scans of a registered window as one point set: every original point, in scan order,
// transformed into the window frame. A point's aggregate index maps back to (scan, point) by
// per-scan offsets, so the map costs nothing per point. Edits go to the scans (see
// AggregateAnnotation); this class only holds geometry.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "model/aggregation/WindowRegistration.h"
#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/schema/LabelSchema.h"

namespace lps {

// A point of the aggregate as the scan it came from knows it.
struct ScanPointRef {
  uint32_t scan = 0;  // index within the window (0 = the window's first scan)
  uint32_t point = 0;
  bool operator==(const ScanPointRef& o) const { return scan == o.scan && point == o.point; }
};

class SequenceAggregate {
 public:
  // Reads the window's scans and registers them with the sequence's poses.
  static Result<SequenceAggregate> build(const SemanticKittiDataset& dataset,
                                         const std::string& sequence, std::size_t first,
                                         std::size_t last);
  // From scans in memory (one per pose of the window) and where their files are.
  static Result<SequenceAggregate> fromScans(RegisteredWindow window,
                                             std::vector<std::shared_ptr<const Scan>> scans,
                                             std::vector<ScanEntry> entries);

  const RegisteredWindow& window() const { return window_; }
  std::size_t size() const { return positions_.size(); }
  std::size_t scanCount() const { return scans_.size(); }
  const Scan& scan(std::size_t s) const { return *scans_[s]; }
  const std::shared_ptr<const Scan>& sharedScan(std::size_t s) const { return scans_[s]; }
  const ScanEntry& entry(std::size_t s) const { return entries_[s]; }

  // Window-frame positions, aggregate order (scan 0's points, then scan 1's, ...).
  const std::vector<Eigen::Vector3f>& positions() const { return positions_; }
  ScanPointRef locate(uint32_t aggregate_index) const;
  uint32_t aggregateIndex(uint32_t scan, uint32_t point) const { return offsets_[scan] + point; }
  // First aggregate index of each scan, plus the total at the end.
  const std::vector<uint32_t>& scanOffsets() const { return offsets_; }
  // Aggregate indices grouped by scan: result[s] holds scan s's point indices, ascending.
  std::vector<std::vector<uint32_t>> splitByScan(const std::vector<uint32_t>& aggregate) const;

  // Heap bytes of the aggregate itself and of the scans it holds.
  std::size_t memoryBytes() const;

 private:
  RegisteredWindow window_;
  std::vector<std::shared_ptr<const Scan>> scans_;
  std::vector<ScanEntry> entries_;
  std::vector<Eigen::Vector3f> positions_;
  std::vector<uint32_t> offsets_;
};

// A distinct colour per scan of the window, so that registration errors show as colour seams.
Rgb scanColour(std::size_t scan_in_window);
// One colour per aggregate point: its scan's colour.
std::vector<Rgb> perScanColours(const SequenceAggregate& aggregate);

}  // namespace lps

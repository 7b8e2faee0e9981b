#include "model/aggregation/SequenceAggregate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lps {

Result<SequenceAggregate> SequenceAggregate::build(const SemanticKittiDataset& dataset,
                                                   const std::string& sequence, std::size_t first,
                                                   std::size_t last) {
  auto window = registerWindow(dataset, sequence, first, last);
  if (!window) return window.error();
  const SequenceInfo& info = *dataset.sequence(sequence);
  std::vector<std::shared_ptr<const Scan>> scans;
  std::vector<ScanEntry> entries;
  for (std::size_t i = first; i <= last; ++i) {
    auto scan = SemanticKittiDataset::loadScan(info.scans[i]);
    if (!scan) return scan.error();
    scans.push_back(std::make_shared<const Scan>(std::move(*scan)));
    entries.push_back(info.scans[i]);
  }
  return fromScans(std::move(*window), std::move(scans), std::move(entries));
}

Result<SequenceAggregate> SequenceAggregate::fromScans(
    RegisteredWindow window, std::vector<std::shared_ptr<const Scan>> scans,
    std::vector<ScanEntry> entries) {
  if (scans.size() != window.scan_to_window.size() || entries.size() != scans.size()) {
    return badInput("aggregate: " + std::to_string(scans.size()) + " scans and " +
                    std::to_string(entries.size()) + " file entries for a window of " +
                    std::to_string(window.scan_to_window.size()) + " poses");
  }
  std::size_t total = 0;
  for (const auto& scan : scans) {
    if (!scan) return badInput("aggregate: a scan of the window is missing");
    total += scan->size();
  }
  // Aggregate indices are uint32 like the scans' point indices (AnnotationDocument's PointSet).
  if (total >= std::numeric_limits<uint32_t>::max()) {
    return badInput("aggregate: " + std::to_string(total) + " points do not fit one aggregate");
  }
  SequenceAggregate aggregate;
  aggregate.window_ = std::move(window);
  aggregate.positions_.reserve(total);
  aggregate.offsets_.reserve(scans.size() + 1);
  for (std::size_t s = 0; s < scans.size(); ++s) {
    aggregate.offsets_.push_back(static_cast<uint32_t>(aggregate.positions_.size()));
    const Eigen::Matrix4f pose = aggregate.window_.scan_to_window[s].cast<float>();
    const Eigen::Matrix3f rotation = pose.topLeftCorner<3, 3>();
    const Eigen::Vector3f translation = pose.topRightCorner<3, 1>();
    for (const LidarPoint& p : scans[s]->points) {
      aggregate.positions_.push_back(rotation * Eigen::Vector3f(p.x, p.y, p.z) + translation);
    }
  }
  aggregate.offsets_.push_back(static_cast<uint32_t>(total));
  aggregate.scans_ = std::move(scans);
  aggregate.entries_ = std::move(entries);
  return aggregate;
}

ScanPointRef SequenceAggregate::locate(uint32_t aggregate_index) const {
  // offsets_ is ascending; the scan is the last offset not above the index.
  const auto it = std::upper_bound(offsets_.begin(), offsets_.end() - 1, aggregate_index);
  const uint32_t scan = static_cast<uint32_t>(it - offsets_.begin()) - 1;
  return {scan, aggregate_index - offsets_[scan]};
}

std::vector<std::vector<uint32_t>> SequenceAggregate::splitByScan(
    const std::vector<uint32_t>& aggregate) const {
  std::vector<std::vector<uint32_t>> by_scan(scans_.size());
  for (uint32_t index : aggregate) {
    if (index >= size()) continue;
    const ScanPointRef ref = locate(index);
    by_scan[ref.scan].push_back(ref.point);
  }
  for (auto& points : by_scan) {
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
  }
  return by_scan;
}

std::size_t SequenceAggregate::memoryBytes() const {
  std::size_t bytes =
      positions_.capacity() * sizeof(Eigen::Vector3f) + offsets_.capacity() * sizeof(uint32_t);
  for (const auto& scan : scans_) {
    bytes += scan->points.capacity() * sizeof(LidarPoint) + scan->rings.capacity() * 2;
  }
  return bytes;
}

Rgb scanColour(std::size_t scan_in_window) {
  // Golden-ratio hue steps: neighbouring scans get clearly different hues.
  const double hue = std::fmod(0.11 + 0.6180339887 * static_cast<double>(scan_in_window), 1.0);
  const double h6 = hue * 6.0;
  const double x = 1.0 - std::fabs(std::fmod(h6, 2.0) - 1.0);
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h6) % 6) {
    case 0:
      r = 1, g = x;
      break;
    case 1:
      r = x, g = 1;
      break;
    case 2:
      g = 1, b = x;
      break;
    case 3:
      g = x, b = 1;
      break;
    case 4:
      r = x, b = 1;
      break;
    default:
      r = 1, b = x;
      break;
  }
  // Saturation 0.65, value 0.95: bright on the dark 3D background.
  auto channel = [](double c) {
    return static_cast<uint8_t>(std::lround(255.0 * 0.95 * (1.0 - 0.65 * (1.0 - c))));
  };
  return Rgb{channel(r), channel(g), channel(b)};
}

std::vector<Rgb> perScanColours(const SequenceAggregate& aggregate) {
  std::vector<Rgb> colours(aggregate.size());
  const auto& offsets = aggregate.scanOffsets();
  for (std::size_t s = 0; s < aggregate.scanCount(); ++s) {
    std::fill(colours.begin() + offsets[s], colours.begin() + offsets[s + 1], scanColour(s));
  }
  return colours;
}

}  // namespace lps

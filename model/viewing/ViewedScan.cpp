#include "model/viewing/ViewedScan.h"

#include <filesystem>

namespace lps {

const PanopticLabels* ViewedScan::displayedLabels() const {
  if (hasLabels()) return &*labels;
  if (hasPrediction()) return &*prediction;
  return nullptr;
}

ViewedScan makeViewedScan(ScanEntry entry, Scan scan, std::optional<PanopticLabels> labels,
                          const ProjectionConfig& projection) {
  ViewedScan viewed;
  viewed.entry = std::move(entry);
  ProjectedScan projected = projectScan(scan, projection);
  viewed.image = std::move(projected.image);
  viewed.warnings = std::move(projected.assignment.warnings);
  viewed.scan = std::move(scan);
  if (labels && labels->size() == viewed.scan.size()) viewed.labels = std::move(labels);
  return viewed;
}

Result<ViewedScanPtr> loadViewedScan(const ScanEntry& entry, const ProjectionConfig& projection) {
  Result<Scan> scan = SemanticKittiDataset::loadScan(entry);
  if (!scan) return scan.error();
  if (scan->size() == 0) return badInput(entry.scan_path + ": the scan has no points");
  std::optional<PanopticLabels> labels;
  std::string label_warning;
  std::error_code ec;
  if (!entry.label_path.empty() && std::filesystem::exists(entry.label_path, ec)) {
    Result<PanopticLabels> read = SemanticKittiDataset::loadLabels(entry, scan->size());
    if (read) {
      labels = std::move(read.value());
    } else {
      label_warning = read.message();
    }
  }
  auto viewed = std::make_shared<ViewedScan>(
      makeViewedScan(entry, std::move(scan.value()), labels, projection));
  if (!label_warning.empty()) viewed->warnings.push_back(label_warning);
  return ViewedScanPtr(std::move(viewed));
}

}  // namespace lps

#include "app/lps/ScanInput.h"

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/nuscenes/NuScenesLabels.h"

namespace lps::cli {

void ScanInput::addOptions(CLI::App& command) {
  command.add_option("scan", scan_path, "Scan file (.bin KITTI, .pcd.bin nuScenes, .pcd)")
      ->required();
  command.add_option("--labels", labels_path, "SemanticKITTI .label file for the scan");
  command.add_option("--format", format, "Point cloud format")
      ->check(CLI::IsMember({"auto", "kitti", "nuscenes", "pcd"}));
  command.add_option("--projection", projection, "Range image projection")
      ->check(CLI::IsMember({"auto", "unfolding", "spherical", "ring"}));
  command.add_option("--width", width, "Range image width in pixels")->check(CLI::Range(8, 65536));
  command.add_option("--schema", schema_path,
                     "Label schema YAML (default: SemanticKITTI; nuScenes for .pcd.bin scans)");
}

Result<Scan> ScanInput::loadScan() const {
  PointCloudFormat f = PointCloudFormat::kAuto;
  if (format == "kitti") f = PointCloudFormat::kKittiBin;
  if (format == "nuscenes") f = PointCloudFormat::kNuScenesBin;
  if (format == "pcd") f = PointCloudFormat::kPcd;
  return readPointCloud(scan_path, f);
}

Result<PanopticLabels> ScanInput::loadLabels(std::size_t point_count) const {
  if (labels_path.empty()) return PanopticLabels();
  if (isNuScenesLabelPath(labels_path)) return readNuScenesLabels(labels_path, point_count);
  return readLabelFile(labels_path, point_count);
}

Result<ProjectionConfig> ScanInput::projectionConfig(const Scan& scan) const {
  ProjectionConfig config;
  if (!parseProjectionKind(projection, config.kind)) {
    return badInput("unknown projection '" + projection + "'");
  }
  if (config.kind == ProjectionKind::kRing && !scan.hasRings()) {
    return badInput(scan.source_path + ": --projection ring needs a format with ring indices");
  }
  config.width = width;
  return config;
}

Result<LoadedScanInput> ScanInput::load() const {
  auto scan = loadScan();
  if (!scan) return scan.error();
  auto labels = loadLabels(scan->size());
  if (!labels) return labels.error();
  auto config = projectionConfig(*scan);
  if (!config) return config.error();
  LoadedScanInput in;
  in.projected = projectScan(*scan, *config);
  in.scan = std::move(*scan);
  in.labels = std::move(*labels);
  return in;
}

}  // namespace lps::cli

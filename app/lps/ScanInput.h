#pragma once
// Options shared by the subcommands that read one scan (info, project).

#include <CLI/CLI.hpp>
#include <string>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/projection/ScanProjector.h"

namespace lps::cli {

// A scan read from disk with its labels (empty without --labels) and its range image.
struct LoadedScanInput {
  Scan scan;
  PanopticLabels labels;
  ProjectedScan projected;
};

struct ScanInput {
  std::string scan_path;
  std::string labels_path;
  std::string format = "auto";      // auto, kitti, nuscenes, pcd
  std::string projection = "auto";  // auto, unfolding, spherical, ring
  int width = 2048;
  std::string schema_path;  // empty: SemanticKITTI (nuScenes for nuScenes scans)

  void addOptions(CLI::App& command);
  Result<Scan> loadScan() const;
  // Empty labels when no --labels was given.
  Result<PanopticLabels> loadLabels(std::size_t point_count) const;
  Result<ProjectionConfig> projectionConfig(const Scan& scan) const;
  // Scan, labels and projection in one go, each step's error returned as it is.
  Result<LoadedScanInput> load() const;
};

}  // namespace lps::cli

#pragma once
// Options shared by the subcommands that read one scan (info, project).

#include <CLI/CLI.hpp>
#include <string>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/projection/ScanProjector.h"

namespace lps::cli {

struct ScanInput {
  std::string scan_path;
  std::string labels_path;
  std::string format = "auto";      // auto, kitti, nuscenes, pcd
  std::string projection = "auto";  // auto, unfolding, spherical, ring
  int width = 2048;

  void addOptions(CLI::App& command);
  Result<Scan> loadScan() const;
  // Empty labels when no --labels was given.
  Result<PanopticLabels> loadLabels(std::size_t point_count) const;
  Result<ProjectionConfig> projectionConfig(const Scan& scan) const;
};

}  // namespace lps::cli

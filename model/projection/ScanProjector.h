#pragma once
// One place that picks a projection method for a scan and builds its range image.

#include <string>

#include "model/core/ChainedSetter.h"
#include "model/core/Scan.h"
#include "model/projection/ProjectionMethods.h"
#include "model/projection/RangeImage.h"

namespace lps {

enum class ProjectionKind { kAuto, kUnfolding, kSpherical, kRing };

struct ProjectionConfig {
  ProjectionKind kind = ProjectionKind::kAuto;  // ring when the scan has rings, else unfolding
  int width = 2048;
  int rows = 64;   // expected rows (unfolding) or image height (spherical)
  int rings = 32;  // image height for ring projection
  double fov_up_degrees = 3.0;
  double fov_down_degrees = -25.0;
  LPS_SETTER(setKind, kind)
  LPS_SETTER(setWidth, width)
  LPS_SETTER(setRows, rows)
  LPS_SETTER(setRings, rings)
};

// "auto", "unfolding", "spherical", "ring"; false when the name is unknown.
bool parseProjectionKind(const std::string& name, ProjectionKind& kind);

PixelAssignment assignPixels(const Scan& scan, const ProjectionConfig& config);

struct ProjectedScan {
  PixelAssignment assignment;
  RangeImage image;
};
ProjectedScan projectScan(const Scan& scan, const ProjectionConfig& config);

}  // namespace lps

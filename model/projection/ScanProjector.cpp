#include "model/projection/ScanProjector.h"

namespace lps {

bool parseProjectionKind(const std::string& name, ProjectionKind& kind) {
  if (name == "auto")
    kind = ProjectionKind::kAuto;
  else if (name == "unfolding")
    kind = ProjectionKind::kUnfolding;
  else if (name == "spherical")
    kind = ProjectionKind::kSpherical;
  else if (name == "ring")
    kind = ProjectionKind::kRing;
  else
    return false;
  return true;
}

PixelAssignment assignPixels(const Scan& scan, const ProjectionConfig& config) {
  ProjectionKind kind = config.kind;
  if (kind == ProjectionKind::kAuto) {
    kind = scan.hasRings() ? ProjectionKind::kRing : ProjectionKind::kUnfolding;
  }
  switch (kind) {
    case ProjectionKind::kSpherical:
      return projectSpherical(scan, SphericalProjectionOptions()
                                        .fovUp(config.fov_up_degrees)
                                        .fovDown(config.fov_down_degrees)
                                        .setHeight(config.rows)
                                        .setWidth(config.width));
    case ProjectionKind::kRing:
      return projectByRing(scan,
                           RingProjectionOptions().setRings(config.rings).setWidth(config.width));
    default:
      return unfoldScan(scan,
                        ScanUnfoldingOptions().setWidth(config.width).expectedRows(config.rows));
  }
}

ProjectedScan projectScan(const Scan& scan, const ProjectionConfig& config) {
  ProjectedScan out;
  out.assignment = assignPixels(scan, config);
  out.image = RangeImage::build(scan, out.assignment);
  return out;
}

}  // namespace lps

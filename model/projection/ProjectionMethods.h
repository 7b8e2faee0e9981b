#pragma once
// The three ways LPS Studio turns a scan into range-image rows and columns.

#include "model/core/ChainedSetter.h"
#include "model/core/Scan.h"
#include "model/projection/PixelAssignment.h"

namespace lps {

// EfficientLPS scan unfolding (paper Sec. "Projection using Scan Unfolding"): KITTI files hold
// the sensor's rows one after the other; a new row starts where yaw drops by more than the
// jump threshold from one point to the next.
struct ScanUnfoldingOptions {
  int width = 2048;
  int expected_rows = 64;
  double yaw_jump_degrees = 310.0;
  LPS_SETTER(setWidth, width)
  LPS_SETTER(expectedRows, expected_rows)
  LPS_SETTER(yawJumpDegrees, yaw_jump_degrees)
};
PixelAssignment unfoldScan(const Scan& scan, const ScanUnfoldingOptions& options = {});

// RangeNet++ spherical projection: rows from the elevation angle within [fov_down, fov_up].
struct SphericalProjectionOptions {
  double fov_up_degrees = 3.0;
  double fov_down_degrees = -25.0;
  int height = 64;
  int width = 2048;
  LPS_SETTER(fovUp, fov_up_degrees)
  LPS_SETTER(fovDown, fov_down_degrees)
  LPS_SETTER(setHeight, height)
  LPS_SETTER(setWidth, width)
};
PixelAssignment projectSpherical(const Scan& scan, const SphericalProjectionOptions& options = {});

// Rows from the laser index the sensor reports (nuScenes); columns from the yaw formula.
struct RingProjectionOptions {
  int rings = 32;
  int width = 1024;
  bool ring_zero_at_top = false;  // nuScenes numbers rings from the lowest beam up
  LPS_SETTER(setRings, rings)
  LPS_SETTER(setWidth, width)
  LPS_SETTER(ringZeroAtTop, ring_zero_at_top)
};
PixelAssignment projectByRing(const Scan& scan, const RingProjectionOptions& options = {});

}  // namespace lps

#pragma once
// Selecting points of the 3D view by where they appear on screen. A stroke projects the cloud
// once (the camera does not move while the user draws); brush, polygon and box then test screen
// positions. "Visible points only" keeps a point when the depth the GPU rendered at its pixel is
// not clearly nearer than the point itself, so points behind a wall stay untouched; "through"
// mode skips that test.

#include <array>
#include <cstdint>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/Scan.h"

namespace lps {

// Widget coordinates (origin top-left, y down) and eye-space depth of every point. Points that
// are not drawn or lie behind the camera get depth <= 0 and are never selected.
struct ScreenProjection {
  int width = 0;
  int height = 0;
  std::vector<float> x;
  std::vector<float> y;
  std::vector<float> depth;  // metres along the viewing direction
};

// `world_to_clip`: row-major 4x4 (VTK's composite projection transform). `drawn` empty = all.
ScreenProjection projectToScreen(const std::vector<LidarPoint>& points,
                                 const std::array<double, 16>& world_to_clip, int width, int height,
                                 const std::vector<uint8_t>& drawn = {});

// A rendered depth buffer: window depth values in [0, 1], row 0 at the bottom (glReadPixels
// order), of a perspective camera with the given clipping range.
struct DepthBuffer {
  int width = 0;
  int height = 0;
  std::vector<float> values;
  double near_plane = 0.5;
  double far_plane = 400.0;
  // Eye-space depth of a window depth value; +inf where nothing was drawn (1.0).
  double eyeDepth(float window_depth) const;
};

struct DepthTestOptions {
  // A point counts as visible when the rendered surface at its pixel is at most this much
  // nearer; points are drawn as squares of a few pixels, so neighbours overlap a little.
  float tolerance_m = 0.3f;
  float relative_tolerance = 0.02f;  // of the point's depth, for far points
  LPS_SETTER(toleranceM, tolerance_m)
  LPS_SETTER(relativeTolerance, relative_tolerance)
};

// One flag per point: on screen and not occluded according to `buffer` (same size as the
// projection, else every on-screen point passes).
std::vector<uint8_t> depthVisiblePoints(const ScreenProjection& projection,
                                        const DepthBuffer& buffer,
                                        const DepthTestOptions& options = DepthTestOptions());

// Points with `eligible` set (empty = all on-screen points) inside the shape, ascending.
std::vector<uint32_t> pointsInScreenCircle(const ScreenProjection& projection,
                                           const std::vector<uint8_t>& eligible, float cx, float cy,
                                           float radius);
// The brush swept from (x0, y0) to (x1, y1): points within `radius` of that segment (one
// stroke step between two mouse samples; StrokeSegment.h).
std::vector<uint32_t> pointsInScreenStroke(const ScreenProjection& projection,
                                           const std::vector<uint8_t>& eligible, float x0, float y0,
                                           float x1, float y1, float radius);
std::vector<uint32_t> pointsInScreenBox(const ScreenProjection& projection,
                                        const std::vector<uint8_t>& eligible, float x0, float y0,
                                        float x1, float y1);
// Even-odd rule; the polygon closes itself.
std::vector<uint32_t> pointsInScreenPolygon(const ScreenProjection& projection,
                                            const std::vector<uint8_t>& eligible,
                                            const std::vector<float>& xs,
                                            const std::vector<float>& ys);

}  // namespace lps

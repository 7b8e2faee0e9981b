#pragma once
// A box or lasso as the user drew it in a 3D view, and the points it selects: the one selection
// the main window's and the aggregate window's box and lasso tools make.

#include <cstdint>
#include <vector>

#include "model/viewing/ScreenSelection.h"

namespace lps {

// In the view's widget coordinates (logical pixels); the projection is in device pixels,
// `device_pixel_ratio` times as many on a high-DPI screen.
struct DrawnShape {
  enum class Kind { kBox, kPolygon };
  Kind kind = Kind::kBox;
  std::vector<double> xs, ys;  // box: two opposite corners; polygon: its vertices
  static DrawnShape box(double x0, double y0, double x1, double y1) {
    return {Kind::kBox, {x0, x1}, {y0, y1}};
  }
  static DrawnShape polygon(const std::vector<float>& xs, const std::vector<float>& ys) {
    return {Kind::kPolygon, {xs.begin(), xs.end()}, {ys.begin(), ys.end()}};
  }
};

// pointsInScreenBox / pointsInScreenPolygon of `shape` scaled to device pixels.
std::vector<uint32_t> pointsInDrawnShape(const ScreenProjection& projection,
                                         const std::vector<uint8_t>& eligible,
                                         const DrawnShape& shape, double device_pixel_ratio);

}  // namespace lps

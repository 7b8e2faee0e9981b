#include "model/viewing/DrawnShape.h"

namespace lps {

std::vector<uint32_t> pointsInDrawnShape(const ScreenProjection& projection,
                                         const std::vector<uint8_t>& eligible,
                                         const DrawnShape& shape, double device_pixel_ratio) {
  if (shape.kind == DrawnShape::Kind::kBox) {
    if (shape.xs.size() < 2 || shape.ys.size() < 2) return {};
    const double r = device_pixel_ratio;
    return pointsInScreenBox(projection, eligible, static_cast<float>(shape.xs[0] * r),
                             static_cast<float>(shape.ys[0] * r),
                             static_cast<float>(shape.xs[1] * r),
                             static_cast<float>(shape.ys[1] * r));
  }
  // Lasso vertices come from the view as floats and scale as floats.
  const float ratio = static_cast<float>(device_pixel_ratio);
  std::vector<float> xs, ys;
  for (double x : shape.xs) xs.push_back(static_cast<float>(x) * ratio);
  for (double y : shape.ys) ys.push_back(static_cast<float>(y) * ratio);
  return pointsInScreenPolygon(projection, eligible, xs, ys);
}

}  // namespace lps

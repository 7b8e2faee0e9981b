#include "model/viewing/PixelLinks.h"

#include <algorithm>

namespace lps {

std::vector<int32_t> pointsAtPixel(const RangeImage& image, int pixel) {
  if (pixel < 0 || pixel >= image.pixelCount()) return {};
  return std::vector<int32_t>(image.pointsAtBegin(pixel), image.pointsAtEnd(pixel));
}

std::vector<int> pixelsOfPoints(const RangeImage& image, const std::vector<int32_t>& points) {
  std::vector<int> out;
  for (int32_t p : points) {
    if (p < 0 || static_cast<std::size_t>(p) >= image.pointCount()) continue;
    const int32_t pixel = image.pixelOfPoint(static_cast<std::size_t>(p));
    if (pixel >= 0) out.push_back(pixel);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace lps

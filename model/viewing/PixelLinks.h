#pragma once
// The links between range-image pixels and scan points that the linked views follow.

#include <cstdint>
#include <vector>

#include "model/projection/RangeImage.h"

namespace lps {

// All points of a pixel, the closest first and the hidden ones after it; empty when the pixel
// is outside the image or has no point.
std::vector<int32_t> pointsAtPixel(const RangeImage& image, int pixel);
// The distinct pixels of `points`, ascending; points without a pixel are skipped.
std::vector<int> pixelsOfPoints(const RangeImage& image, const std::vector<int32_t>& points);

}  // namespace lps

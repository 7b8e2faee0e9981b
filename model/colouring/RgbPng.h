#pragma once
// PNG bytes of an RGB picture, so that callers of model/ write images without OpenCV (which is
// private to lps_model).

#include <vector>

#include "model/core/Result.h"
#include "model/schema/LabelSchema.h"

namespace lps {

// `pixels` row by row, top row first: width x height entries.
Result<std::vector<unsigned char>> encodeRgbPng(const std::vector<Rgb>& pixels, int width,
                                                int height);

}  // namespace lps

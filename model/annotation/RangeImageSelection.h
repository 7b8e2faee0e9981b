#pragma once
// Point selections made in the range image: a brush disk around a pixel and a region fill by
// range continuity. Both can reach the points hidden behind a pixel's closest point (about 40% of
// a KITTI scan at 64 x 2048), which point_labeler users could not label.

#include <cstdint>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/Result.h"
#include "model/projection/RangeImage.h"

namespace lps {

// Which of a pixel's points a selection takes.
struct HiddenPointOptions {
  bool include_hidden = false;
  // Hidden points count when their range exceeds the pixel's closest range by at most this.
  float hidden_range_tolerance = 0.5f;  // metres
  LPS_SETTER(includeHidden, include_hidden)
  LPS_SETTER(hiddenRangeTolerance, hidden_range_tolerance)
};

struct BrushOptions {
  float radius_pixels = 5.f;
  bool wrap_columns = true;  // the image is a 360 degree panorama
  HiddenPointOptions hidden;
  LPS_SETTER(radiusPixels, radius_pixels)
  LPS_SETTER(wrapColumns, wrap_columns)
  LPS_SETTER(hiddenPoints, hidden)
};

struct RegionFillOptions {
  // Neighbouring pixels join the region when their ranges differ by at most this.
  float range_tolerance = 0.3f;  // metres
  bool wrap_columns = true;
  bool eight_connected = false;
  HiddenPointOptions hidden;
  LPS_SETTER(rangeTolerance, range_tolerance)
  LPS_SETTER(wrapColumns, wrap_columns)
  LPS_SETTER(eightConnected, eight_connected)
  LPS_SETTER(hiddenPoints, hidden)
};

// Pixels whose centre is within the radius of (row, col); empty pixels are skipped.
std::vector<int> brushPixels(const RangeImage& image, int row, int col,
                             const BrushOptions& options);
Result<std::vector<uint32_t>> brushPoints(const RangeImage& image, int row, int col,
                                          const BrushOptions& options);
// The brush swept from pixel (row0, col0) to (row1, col1), one stroke step between two mouse
// samples: pixels whose centre is within the radius of the segment joining the two centres
// (StrokeSegment.h); empty pixels skipped, ascending. The segment runs across the image as
// drawn; with wrap_columns the disk around it wraps at the 360 degree seam, as brushPixels.
std::vector<int> brushStrokePixels(const RangeImage& image, int row0, int col0, int row1, int col1,
                                   const BrushOptions& options);

// Flood fill from the seed over occupied pixels; ascending pixel indices. Empty seed: none.
Result<std::vector<int>> regionFillPixels(const RangeImage& image, int seed_row, int seed_col,
                                          const RegionFillOptions& options);
Result<std::vector<uint32_t>> regionFillPoints(const RangeImage& image, int seed_row, int seed_col,
                                               const RegionFillOptions& options);

// A polygon drawn in the range image, vertices in pixel coordinates (x = column, y = row; the
// centre of pixel (r, c) is (c + 0.5, r + 0.5)). It does not wrap around the 360 degree seam.
struct PixelPolygon {
  std::vector<float> xs;
  std::vector<float> ys;
};

// Occupied pixels whose centre is inside the polygon (even-odd rule), ascending.
Result<std::vector<int>> lassoPixels(const RangeImage& image, const PixelPolygon& polygon);
Result<std::vector<uint32_t>> lassoPoints(const RangeImage& image, const PixelPolygon& polygon,
                                          const HiddenPointOptions& hidden);

// The points of the pixels (the closest one, plus hidden ones when asked), ascending, unique.
std::vector<uint32_t> pointsOfPixels(const RangeImage& image, const std::vector<int>& pixels,
                                     const HiddenPointOptions& hidden);

// Same, among the points a tool may touch (`editable`, one flag per point): the first editable
// point of a pixel stands in for the closest one, because that is the point the range image
// shows when filters hide the ones in front; the hidden-point tolerance counts from it.
std::vector<uint32_t> editablePointsOfPixels(const RangeImage& image,
                                             const std::vector<int>& pixels,
                                             const HiddenPointOptions& hidden,
                                             const std::vector<uint8_t>& editable);

}  // namespace lps

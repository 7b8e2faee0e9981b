#include "model/annotation/RangeImageSelection.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "model/annotation/StrokeSegment.h"

namespace lps {
namespace {

Status checkPixel(const RangeImage& image, int row, int col) {
  if (row < 0 || row >= image.height() || col < 0 || col >= image.width()) {
    return badInput("pixel (" + std::to_string(row) + ", " + std::to_string(col) +
                    ") is outside the " + std::to_string(image.height()) + " x " +
                    std::to_string(image.width()) + " range image");
  }
  return Status::ok();
}

// Column after a step, wrapped or -1 when it leaves a non-wrapping image.
int stepColumn(int col, int step, int width, bool wrap) {
  const int c = col + step;
  if (c >= 0 && c < width) return c;
  if (!wrap) return -1;
  return ((c % width) + width) % width;
}

}  // namespace

std::vector<uint32_t> pointsOfPixels(const RangeImage& image, const std::vector<int>& pixels,
                                     const HiddenPointOptions& hidden) {
  std::vector<uint32_t> out;
  for (int pixel : pixels) {
    const int32_t* begin = image.pointsAtBegin(pixel);
    const int32_t* end = image.pointsAtEnd(pixel);
    if (begin == end) continue;
    out.push_back(static_cast<uint32_t>(*begin));
    if (!hidden.include_hidden) continue;
    const float front = image.range(pixel);
    const auto& ranges = image.pointRanges();
    // Points are ordered closest first, so the first one beyond the tolerance ends the pixel.
    for (const int32_t* p = begin + 1;
         p != end && ranges[*p] - front <= hidden.hidden_range_tolerance; ++p) {
      out.push_back(static_cast<uint32_t>(*p));
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<uint32_t> editablePointsOfPixels(const RangeImage& image,
                                             const std::vector<int>& pixels,
                                             const HiddenPointOptions& hidden,
                                             const std::vector<uint8_t>& editable) {
  if (editable.size() != image.pointCount()) return pointsOfPixels(image, pixels, hidden);
  std::vector<uint32_t> out;
  const auto& ranges = image.pointRanges();
  for (int pixel : pixels) {
    const int32_t* p = image.pointsAtBegin(pixel);
    const int32_t* end = image.pointsAtEnd(pixel);
    while (p != end && !editable[*p]) ++p;
    if (p == end) continue;
    const float front = ranges[*p];
    out.push_back(static_cast<uint32_t>(*p));
    if (!hidden.include_hidden) continue;
    for (++p; p != end && ranges[*p] - front <= hidden.hidden_range_tolerance; ++p) {
      if (editable[*p]) out.push_back(static_cast<uint32_t>(*p));
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> brushPixels(const RangeImage& image, int row, int col,
                             const BrushOptions& options) {
  // A dab is a stroke that does not move.
  return brushStrokePixels(image, row, col, row, col, options);
}

std::vector<int> brushStrokePixels(const RangeImage& image, int row0, int col0, int row1, int col1,
                                   const BrushOptions& options) {
  const float r = std::max(options.radius_pixels, 0.f);
  const int reach = static_cast<int>(std::floor(r));
  const int w = image.width();
  // The segment runs across the image as drawn (a drag from column 10 to 2040 crosses the
  // whole view); only the disk around it wraps at the seam.
  const int dcol = col1 - col0, drow = row1 - row0;
  const double r2 = static_cast<double>(r) * r;
  const int dc_first = std::min(0, dcol) - reach, dc_last = std::max(0, dcol) + reach;
  std::vector<int> pixels;
  for (int dr = std::min(0, drow) - reach; dr <= std::max(0, drow) + reach; ++dr) {
    const int rr = row0 + dr;
    if (rr < 0 || rr >= image.height()) continue;
    for (int dc = dc_first; dc <= dc_last; ++dc) {
      if (squaredDistanceToSegment(dc, dr, 0, 0, dcol, drow) > r2) continue;
      const int cc = stepColumn(col0, dc, w, options.wrap_columns);
      if (cc < 0) continue;
      const int pixel = image.pixelIndex(rr, cc);
      if (image.pointCountAt(pixel) > 0) pixels.push_back(pixel);
    }
  }
  std::sort(pixels.begin(), pixels.end());
  pixels.erase(std::unique(pixels.begin(), pixels.end()), pixels.end());
  return pixels;
}

Result<std::vector<uint32_t>> brushPoints(const RangeImage& image, int row, int col,
                                          const BrushOptions& options) {
  if (auto s = checkPixel(image, row, col); !s) return s.error();
  return pointsOfPixels(image, brushPixels(image, row, col, options), options.hidden);
}

Result<std::vector<int>> regionFillPixels(const RangeImage& image, int seed_row, int seed_col,
                                          const RegionFillOptions& options) {
  if (auto s = checkPixel(image, seed_row, seed_col); !s) return s.error();
  const int seed = image.pixelIndex(seed_row, seed_col);
  std::vector<int> region;
  if (image.pointCountAt(seed) == 0) return region;
  std::vector<bool> visited(image.pixelCount(), false);
  std::vector<int> frontier{seed};
  visited[seed] = true;
  const int w = image.width();
  while (!frontier.empty()) {
    const int pixel = frontier.back();
    frontier.pop_back();
    region.push_back(pixel);
    const int row = pixel / w, col = pixel % w;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || (!options.eight_connected && dr != 0 && dc != 0)) continue;
        const int rr = row + dr;
        const int cc = stepColumn(col, dc, w, options.wrap_columns);
        if (rr < 0 || rr >= image.height() || cc < 0) continue;
        const int next = image.pixelIndex(rr, cc);
        if (visited[next] || image.pointCountAt(next) == 0) continue;
        if (std::fabs(image.range(next) - image.range(pixel)) > options.range_tolerance) continue;
        visited[next] = true;
        frontier.push_back(next);
      }
    }
  }
  std::sort(region.begin(), region.end());
  return region;
}

Result<std::vector<uint32_t>> regionFillPoints(const RangeImage& image, int seed_row, int seed_col,
                                               const RegionFillOptions& options) {
  auto pixels = regionFillPixels(image, seed_row, seed_col, options);
  if (!pixels) return pixels.error();
  return pointsOfPixels(image, *pixels, options.hidden);
}

Result<std::vector<int>> lassoPixels(const RangeImage& image, const PixelPolygon& polygon) {
  const std::size_t n = polygon.xs.size();
  if (n != polygon.ys.size() || n < 3) {
    return badInput("a lasso needs at least three vertices with x and y each");
  }
  float min_y = polygon.ys[0], max_y = polygon.ys[0];
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(polygon.xs[k]) || !std::isfinite(polygon.ys[k])) {
      return badInput("lasso vertex " + std::to_string(k) + " is not a finite position");
    }
    min_y = std::min(min_y, polygon.ys[k]);
    max_y = std::max(max_y, polygon.ys[k]);
  }
  std::vector<int> pixels;
  // Clamped before the casts so that far-away vertices cannot overflow an int.
  const float rows = static_cast<float>(image.height()), cols = static_cast<float>(image.width());
  const int first_row = static_cast<int>(std::floor(std::clamp(min_y, 0.f, rows)));
  const int last_row =
      std::min(image.height() - 1, static_cast<int>(std::ceil(std::clamp(max_y, 0.f, rows))));
  std::vector<float> crossings;
  for (int row = first_row; row <= last_row; ++row) {
    // Scanline through the pixel centres: the edges it crosses bound the inside spans.
    const float y = static_cast<float>(row) + 0.5f;
    crossings.clear();
    for (std::size_t k = 0; k < n; ++k) {
      const float y0 = polygon.ys[k], y1 = polygon.ys[(k + 1) % n];
      if ((y0 <= y) == (y1 <= y)) continue;  // half-open rule: a vertex on the line counts once
      const float x0 = polygon.xs[k], x1 = polygon.xs[(k + 1) % n];
      crossings.push_back(x0 + (y - y0) / (y1 - y0) * (x1 - x0));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      // Centres c + 0.5 in [left, right).
      const float left = std::clamp(crossings[k] - 0.5f, -1.f, cols);
      const float right = std::clamp(crossings[k + 1] - 0.5f, -1.f, cols);
      const int from = std::max(0, static_cast<int>(std::ceil(left)));
      const int to = std::min(image.width() - 1, static_cast<int>(std::ceil(right)) - 1);
      for (int col = from; col <= to; ++col) {
        const int pixel = image.pixelIndex(row, col);
        if (image.pointCountAt(pixel) > 0) pixels.push_back(pixel);
      }
    }
  }
  return pixels;
}

Result<std::vector<uint32_t>> lassoPoints(const RangeImage& image, const PixelPolygon& polygon,
                                          const HiddenPointOptions& hidden) {
  auto pixels = lassoPixels(image, polygon);
  if (!pixels) return pixels.error();
  return pointsOfPixels(image, *pixels, hidden);
}

}  // namespace lps

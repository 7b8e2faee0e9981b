#pragma once
// A projected scan: five channels (range, intensity, x, y, z) of H x W pixels, the closest point
// shown per pixel, and the full maps pixel -> points (closest first) and point -> pixel, so that
// points hidden behind a closer one can still be reached.

#include <cstdint>
#include <vector>

#include "model/core/Scan.h"
#include "model/projection/PixelAssignment.h"

namespace lps {

enum class RangeChannel : int { kRange = 0, kIntensity = 1, kX = 2, kY = 3, kZ = 4 };
constexpr int kRangeImageChannels = 5;

class RangeImage {
 public:
  RangeImage() = default;
  // Orders each pixel's points by range; empty pixels have 0 in every channel.
  static RangeImage build(const Scan& scan, const PixelAssignment& assignment);

  int height() const { return height_; }
  int width() const { return width_; }
  int pixelCount() const { return height_ * width_; }
  int pixelIndex(int row, int col) const { return row * width_ + col; }

  float at(RangeChannel c, int row, int col) const {
    return channels_[(static_cast<int>(c) * height_ + row) * width_ + col];
  }
  float range(int pixel) const { return channels_[pixel]; }
  // Channel-major 5 x H x W, the network's input order.
  const std::vector<float>& channels() const { return channels_; }

  // -1 when the pixel has no point.
  int32_t closestPoint(int pixel) const {
    return offsets_[pixel] == offsets_[pixel + 1] ? -1 : points_[offsets_[pixel]];
  }
  int pointCountAt(int pixel) const { return offsets_[pixel + 1] - offsets_[pixel]; }
  const int32_t* pointsAtBegin(int pixel) const { return points_.data() + offsets_[pixel]; }
  const int32_t* pointsAtEnd(int pixel) const { return points_.data() + offsets_[pixel + 1]; }
  // -1 for points with no pixel.
  int32_t pixelOfPoint(std::size_t point) const { return pixel_of_point_[point]; }
  const std::vector<int32_t>& pixelOfPoint() const { return pixel_of_point_; }
  // Range of every point (0 for non-finite ones), kept for back-projection.
  const std::vector<float>& pointRanges() const { return point_ranges_; }

  std::size_t pointCount() const { return pixel_of_point_.size(); }
  std::size_t projectedPointCount() const { return points_.size(); }
  int occupiedPixelCount() const;
  // Share of all points that are not the closest at their pixel (or have no pixel at all).
  double hiddenFraction() const;

  // Per-pixel value of the closest point of each pixel, `empty` where there is none.
  std::vector<uint32_t> pixelLabels(const std::vector<uint32_t>& point_labels,
                                    uint32_t empty = 0) const;

 private:
  int height_ = 0;
  int width_ = 0;
  std::vector<float> channels_;
  std::vector<int32_t> offsets_;  // CSR over pixels, size H*W + 1
  std::vector<int32_t> points_;
  std::vector<int32_t> pixel_of_point_;
  std::vector<float> point_ranges_;
};

// Bilinear resize of the channels (network input) and nearest resize of a label image, as the
// paper does for its 4096 x 256 training size.
std::vector<float> resizeChannelsBilinear(const std::vector<float>& channels, int channel_count,
                                          int height, int width, int new_height, int new_width);
std::vector<uint32_t> resizeLabelsNearest(const std::vector<uint32_t>& labels, int height,
                                          int width, int new_height, int new_width);

}  // namespace lps

#include "model/projection/RangeImage.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace lps {

RangeImage RangeImage::build(const Scan& scan, const PixelAssignment& a) {
  RangeImage img;
  img.height_ = a.height;
  img.width_ = a.width;
  const int pixels = a.height * a.width;
  const std::size_t n = scan.size();
  img.pixel_of_point_.assign(n, -1);
  img.point_ranges_.assign(n, 0.f);
  img.offsets_.assign(pixels + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (scan.points[i].isFinite()) img.point_ranges_[i] = scan.points[i].range();
    if (!a.hasPixel(i)) continue;
    const int p = a.row[i] * a.width + a.column[i];
    img.pixel_of_point_[i] = p;
    ++img.offsets_[p + 1];
  }
  for (int p = 0; p < pixels; ++p) img.offsets_[p + 1] += img.offsets_[p];
  img.points_.resize(img.offsets_[pixels]);
  std::vector<int32_t> fill(img.offsets_.begin(), img.offsets_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const int p = img.pixel_of_point_[i];
    if (p >= 0) img.points_[fill[p]++] = static_cast<int32_t>(i);
  }
  const auto& ranges = img.point_ranges_;
  img.channels_.assign(static_cast<std::size_t>(kRangeImageChannels) * pixels, 0.f);
  for (int p = 0; p < pixels; ++p) {
    int32_t* begin = img.points_.data() + img.offsets_[p];
    int32_t* end = img.points_.data() + img.offsets_[p + 1];
    if (begin == end) continue;
    if (end - begin > 1) {
      // Stable on ties so that equal ranges keep file order.
      std::stable_sort(begin, end, [&](int32_t l, int32_t r) { return ranges[l] < ranges[r]; });
    }
    const LidarPoint& q = scan.points[*begin];
    img.channels_[0 * pixels + p] = ranges[*begin];
    img.channels_[1 * pixels + p] = q.intensity;
    img.channels_[2 * pixels + p] = q.x;
    img.channels_[3 * pixels + p] = q.y;
    img.channels_[4 * pixels + p] = q.z;
  }
  return img;
}

int RangeImage::occupiedPixelCount() const {
  int occupied = 0;
  for (int p = 0; p < pixelCount(); ++p) occupied += offsets_[p] != offsets_[p + 1];
  return occupied;
}

double RangeImage::hiddenFraction() const {
  if (pointCount() == 0) return 0.0;
  return 1.0 - static_cast<double>(occupiedPixelCount()) / static_cast<double>(pointCount());
}

std::vector<uint32_t> RangeImage::pixelLabels(const std::vector<uint32_t>& point_labels,
                                              uint32_t empty) const {
  std::vector<uint32_t> out(pixelCount(), empty);
  for (int p = 0; p < pixelCount(); ++p) {
    const int32_t i = closestPoint(p);
    if (i >= 0) out[p] = point_labels[i];
  }
  return out;
}

std::vector<float> resizeChannelsBilinear(const std::vector<float>& channels, int channel_count,
                                          int height, int width, int new_height, int new_width) {
  std::vector<float> out(static_cast<std::size_t>(channel_count) * new_height * new_width);
  for (int c = 0; c < channel_count; ++c) {
    const cv::Mat src(height, width, CV_32F,
                      const_cast<float*>(channels.data()) + static_cast<std::size_t>(c) * height * width);
    cv::Mat dst(new_height, new_width, CV_32F,
                out.data() + static_cast<std::size_t>(c) * new_height * new_width);
    cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_LINEAR);
  }
  return out;
}

std::vector<uint32_t> resizeLabelsNearest(const std::vector<uint32_t>& labels, int height,
                                          int width, int new_height, int new_width) {
  // Nearest neighbour by index arithmetic: exact for any 32-bit value.
  std::vector<uint32_t> out(static_cast<std::size_t>(new_height) * new_width);
  for (int r = 0; r < new_height; ++r) {
    const int sr = std::min(height - 1, static_cast<int>((r + 0.5) * height / new_height));
    for (int c = 0; c < new_width; ++c) {
      const int sc = std::min(width - 1, static_cast<int>((c + 0.5) * width / new_width));
      out[static_cast<std::size_t>(r) * new_width + c] = labels[static_cast<std::size_t>(sr) * width + sc];
    }
  }
  return out;
}

}  // namespace lps

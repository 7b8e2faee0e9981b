#include "model/projection/RangeImage.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace lps {

namespace {

// Stable insertion sort by range: pixels hold a handful of points, and std::stable_sort would
// allocate a buffer for each of them.
void sortByRange(int32_t* begin, int32_t* end, const float* ranges) {
  for (int32_t* i = begin + 1; i < end; ++i) {
    const int32_t point = *i;
    const float range = ranges[point];
    int32_t* j = i;
    for (; j > begin && range < ranges[*(j - 1)]; --j) *j = *(j - 1);
    *j = point;
  }
}

}  // namespace

RangeImage RangeImage::build(const Scan& scan, const PixelAssignment& a) {
  RangeImage img;
  img.height_ = a.height;
  img.width_ = a.width;
  const int pixels = a.height * a.width;
  const std::size_t n = scan.size();
  const LidarPoint* points = scan.points.data();
  img.pixel_of_point_.resize(n);
  img.point_ranges_.resize(n);
  img.offsets_.assign(pixels + 1, 0);
  float* ranges = img.point_ranges_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& q = points[i];
    // v * 0 is 0 for finite v and NaN otherwise: isFinite() in a loop that vectorises.
    const bool finite = (q.x * 0.f + q.y * 0.f + q.z * 0.f + q.intensity * 0.f) == 0.f;
    const float range = q.range();
    ranges[i] = finite ? range : 0.f;
  }
  int32_t* pixel_of_point = img.pixel_of_point_.data();
  int32_t* count = img.offsets_.data() + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const int32_t row = a.row[i];
    const int32_t p = row >= 0 ? row * a.width + a.column[i] : -1;
    pixel_of_point[i] = p;
    if (p >= 0) ++count[p];
  }
  for (int p = 0; p < pixels; ++p) img.offsets_[p + 1] += img.offsets_[p];
  img.points_.resize(img.offsets_[pixels]);
  // Scatter with offsets_[p] as the cursor of pixel p, which leaves it at the start of p + 1;
  // one shift restores it.
  int32_t* cursor = img.offsets_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const int32_t p = pixel_of_point[i];
    if (p >= 0) img.points_[cursor[p]++] = static_cast<int32_t>(i);
  }
  std::copy_backward(img.offsets_.begin(), img.offsets_.end() - 1, img.offsets_.end());
  img.offsets_[0] = 0;
  img.channels_.assign(static_cast<std::size_t>(kRangeImageChannels) * pixels, 0.f);
  float* channel = img.channels_.data();
  const int32_t* offsets = img.offsets_.data();
  int32_t* pixel_points = img.points_.data();
  for (int p = 0; p < pixels; ++p) {
    const int32_t begin = offsets[p], end = offsets[p + 1];
    if (begin == end) continue;
    if (end - begin > 1) sortByRange(pixel_points + begin, pixel_points + end, ranges);
    const int32_t closest = pixel_points[begin];
    const LidarPoint& q = points[closest];
    channel[0 * pixels + p] = ranges[closest];
    channel[1 * pixels + p] = q.intensity;
    channel[2 * pixels + p] = q.x;
    channel[3 * pixels + p] = q.y;
    channel[4 * pixels + p] = q.z;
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
    const cv::Mat src(
        height, width, CV_32F,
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
      out[static_cast<std::size_t>(r) * new_width + c] =
          labels[static_cast<std::size_t>(sr) * width + sc];
    }
  }
  return out;
}

}  // namespace lps

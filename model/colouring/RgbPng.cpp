#include "model/colouring/RgbPng.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace lps {

Result<std::vector<unsigned char>> encodeRgbPng(const std::vector<Rgb>& pixels, int width,
                                                int height) {
  if (width <= 0 || height <= 0) return badInput("a PNG needs a positive width and height");
  if (pixels.size() != static_cast<std::size_t>(width) * height) {
    return internalError("PNG: " + std::to_string(pixels.size()) + " pixels for a " +
                         std::to_string(width) + " x " + std::to_string(height) + " image");
  }
  cv::Mat bgr(height, width, CV_8UC3);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const Rgb& p = pixels[static_cast<std::size_t>(r) * width + c];
      bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(p.b, p.g, p.r);
    }
  }
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", bgr, png)) return internalError("PNG encoding failed");
  return png;
}

}  // namespace lps

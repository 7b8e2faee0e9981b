// PNG output without OpenCV in the caller: encodeRgbPng and the scan preview, decoded again here
// (the test links OpenCV itself) and compared pixel by pixel with hand-made pictures.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "model/colouring/RgbPng.h"
#include "model/simulation/ScanPreviewRenderer.h"

namespace lps {
namespace {

cv::Mat decode(const std::vector<unsigned char>& png) {
  return cv::imdecode(png, cv::IMREAD_COLOR);  // BGR
}

TEST(RgbPng, DecodesToTheSamePixelsRowByRow) {
  const std::vector<Rgb> pixels = {{255, 0, 0},  {0, 255, 0}, {0, 0, 255},
                                   {10, 20, 30}, {0, 0, 0},   {255, 255, 255}};
  auto png = encodeRgbPng(pixels, 3, 2);
  ASSERT_TRUE(png) << png.message();
  const cv::Mat image = decode(*png);
  ASSERT_EQ(image.rows, 2);
  ASSERT_EQ(image.cols, 3);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) {
      const Rgb& want = pixels[r * 3 + c];
      const cv::Vec3b got = image.at<cv::Vec3b>(r, c);
      EXPECT_EQ(got, cv::Vec3b(want.b, want.g, want.r)) << "pixel " << r << ", " << c;
    }
  }
}

TEST(RgbPng, RefusesASizeThatDoesNotMatchThePixels) {
  EXPECT_FALSE(encodeRgbPng(std::vector<Rgb>(5), 3, 2));
  EXPECT_FALSE(encodeRgbPng({}, 0, 0));
}

// A camera at the origin looking along +x sees a point on the x axis at the image centre.
TEST(ScanPreviewPng, DrawsAPointOnTheAxisAtTheCentreOverTheBackground) {
  Scan scan;
  LidarPoint p;
  p.x = 10.f;
  scan.points.push_back(p);
  ScanPreviewOptions o = ScanPreviewOptions().setSize(9, 7).eye(0, 0, 0).target(1, 0, 0);
  o.splat = 1;
  auto png = renderScanPreviewPng(scan, {Rgb{200, 100, 50}}, o);
  ASSERT_TRUE(png) << png.message();
  const cv::Mat image = decode(*png);
  ASSERT_EQ(image.cols, 9);
  ASSERT_EQ(image.rows, 7);
  int coloured = 0;
  for (int r = 0; r < 7; ++r) {
    for (int c = 0; c < 9; ++c) {
      const cv::Vec3b got = image.at<cv::Vec3b>(r, c);
      // u = round(0.5 * 9) = 5 (std::lround rounds halves away from zero), v = round(3.5) = 4.
      if (r == 4 && c == 5) {
        EXPECT_EQ(got, cv::Vec3b(50, 100, 200));
      } else {
        EXPECT_EQ(got, cv::Vec3b(24, 20, 18)) << "background at " << r << ", " << c;
      }
      coloured += got == cv::Vec3b(50, 100, 200);
    }
  }
  EXPECT_EQ(coloured, 1);
}

}  // namespace
}  // namespace lps

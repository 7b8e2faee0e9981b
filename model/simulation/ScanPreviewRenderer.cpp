#include "model/simulation/ScanPreviewRenderer.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace lps {

cv::Mat renderScanPreview(const Scan& scan, const std::vector<Rgb>& colors,
                          const ScanPreviewOptions& o) {
  cv::Mat image(o.height, o.width, CV_8UC3, cv::Scalar(24, 20, 18));
  std::vector<float> depth(static_cast<std::size_t>(o.width) * o.height,
                           std::numeric_limits<float>::infinity());
  // Camera basis: forward towards the target, right = forward x up, down = forward x right.
  const Eigen::Vector3d eye(o.eye_x, o.eye_y, o.eye_z);
  const Eigen::Vector3d forward =
      (Eigen::Vector3d(o.target_x, o.target_y, o.target_z) - eye).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  for (std::size_t i = 0; i < scan.size() && i < colors.size(); ++i) {
    const LidarPoint& p = scan.points[i];
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - eye;
    const double z = d.dot(forward);
    if (z < 0.5) continue;
    const int u = static_cast<int>(std::lround(0.5 * o.width + o.focal * d.dot(right) / z));
    const int v = static_cast<int>(std::lround(0.5 * o.height + o.focal * d.dot(down) / z));
    const cv::Vec3b bgr(colors[i].b, colors[i].g, colors[i].r);
    for (int dv = 0; dv < o.splat; ++dv) {
      for (int du = 0; du < o.splat; ++du) {
        const int x = u + du, y = v + dv;
        if (x < 0 || y < 0 || x >= o.width || y >= o.height) continue;
        float& best = depth[static_cast<std::size_t>(y) * o.width + x];
        if (z >= best) continue;
        best = static_cast<float>(z);
        image.at<cv::Vec3b>(y, x) = bgr;
      }
    }
  }
  return image;
}

}  // namespace lps

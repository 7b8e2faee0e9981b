#include "model/simulation/ScanPreviewRenderer.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "model/colouring/RgbPng.h"

namespace lps {

Result<std::vector<unsigned char>> renderScanPreviewPng(const Scan& scan,
                                                        const std::vector<Rgb>& colours,
                                                        const ScanPreviewOptions& o) {
  if (o.width <= 0 || o.height <= 0) return badInput("scan preview: image size must be positive");
  const std::size_t pixel_count = static_cast<std::size_t>(o.width) * o.height;
  std::vector<Rgb> image(pixel_count, Rgb{18, 20, 24});
  std::vector<float> depth(pixel_count, std::numeric_limits<float>::infinity());
  // Camera basis: forward towards the target, right = forward x up, down = forward x right.
  const Eigen::Vector3d eye(o.eye_x, o.eye_y, o.eye_z);
  const Eigen::Vector3d forward =
      (Eigen::Vector3d(o.target_x, o.target_y, o.target_z) - eye).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  for (std::size_t i = 0; i < scan.size() && i < colours.size(); ++i) {
    const LidarPoint& p = scan.points[i];
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - eye;
    const double z = d.dot(forward);
    if (z < 0.5) continue;
    const int u = static_cast<int>(std::lround(0.5 * o.width + o.focal * d.dot(right) / z));
    const int v = static_cast<int>(std::lround(0.5 * o.height + o.focal * d.dot(down) / z));
    for (int dv = 0; dv < o.splat; ++dv) {
      for (int du = 0; du < o.splat; ++du) {
        const int x = u + du, y = v + dv;
        if (x < 0 || y < 0 || x >= o.width || y >= o.height) continue;
        const std::size_t pixel = static_cast<std::size_t>(y) * o.width + x;
        if (z >= depth[pixel]) continue;
        depth[pixel] = static_cast<float>(z);
        image[pixel] = colours[i];
      }
    }
  }
  return encodeRgbPng(image, o.width, o.height);
}

}  // namespace lps

#include "model/assist/ScanIcp.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <unordered_set>

#include "model/assist/PointGrid.h"
#include "model/assist/PointNormals.h"
#include "model/core/Ratio.h"

namespace lps {
namespace {

// One point per occupied voxel (the first in scan order), so the solve is not dominated by the
// dense ground next to the sensor.
std::vector<Eigen::Vector3f> thinned(const std::vector<Eigen::Vector3f>& points, float voxel) {
  std::unordered_set<uint64_t> seen;
  seen.reserve(points.size() / 4 + 16);
  std::vector<Eigen::Vector3f> out;
  const float inv = 1.f / voxel;
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3f c = (p * inv).array().floor();
    const uint64_t key = (static_cast<uint64_t>(static_cast<int64_t>(c.x()) + (1 << 20)) << 42) |
                         (static_cast<uint64_t>(static_cast<int64_t>(c.y()) + (1 << 20)) << 21) |
                         static_cast<uint64_t>(static_cast<int64_t>(c.z()) + (1 << 20));
    if (seen.insert(key).second) out.push_back(p);
  }
  return out;
}

Eigen::Matrix4d increment(const Eigen::Matrix<double, 6, 1>& x) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  const Eigen::Vector3d w = x.head<3>();
  const double angle = w.norm();
  if (angle > 0) m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  m.topRightCorner<3, 1>() = x.tail<3>();
  return m;
}

}  // namespace

std::vector<Eigen::Vector3f> scanPositions(const Scan& scan) {
  std::vector<Eigen::Vector3f> out(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const LidarPoint& p = scan.points[i];
    out[i] = Eigen::Vector3f(p.x, p.y, p.z);
  }
  return out;
}

std::vector<Eigen::Vector3f> transformedPositions(const Scan& scan, const Eigen::Matrix4d& m) {
  const Eigen::Matrix3f r = m.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = m.topRightCorner<3, 1>().cast<float>();
  std::vector<Eigen::Vector3f> out = scanPositions(scan);
  for (Eigen::Vector3f& p : out) p = r * p + t;
  return out;
}

IcpResult registerScans(const Scan& source, const Scan& target, const Eigen::Matrix4d& initial,
                        const IcpOptions& o) {
  const std::vector<Eigen::Vector3f> src = thinned(scanPositions(source), o.voxel);
  const std::vector<Eigen::Vector3f> dst = thinned(scanPositions(target), o.voxel);
  const std::vector<Eigen::Vector3f> normals =
      pointNormals(PointGrid(dst, o.normal_radius), o.normal_radius);

  IcpResult result;
  result.source_to_target = initial;
  for (const IcpStage& stage : o.stages) {
    const PointGrid grid(dst, stage.max_pair_distance);
    const double k2 = static_cast<double>(stage.kernel_scale) * stage.kernel_scale;
    for (int it = 0; it < o.max_iterations; ++it) {
      ++result.iterations;
      const Eigen::Matrix3d r = result.source_to_target.topLeftCorner<3, 3>();
      const Eigen::Vector3d t = result.source_to_target.topRightCorner<3, 1>();
      Eigen::Matrix<double, 6, 6> h = Eigen::Matrix<double, 6, 6>::Zero();
      Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
      std::size_t pairs = 0;
      double squared = 0;
      for (const Eigen::Vector3f& s : src) {
        const Eigen::Vector3d p = r * s.cast<double>() + t;
        const int64_t j = grid.nearest(p.cast<float>(), stage.max_pair_distance);
        if (j < 0 || normals[j].isZero()) continue;
        const Eigen::Vector3d n = normals[j].cast<double>();
        const double residual = n.dot(p - dst[j].cast<double>());
        Eigen::Matrix<double, 6, 1> jac;
        jac.head<3>() = p.cross(n);
        jac.tail<3>() = n;
        const double denom = k2 + residual * residual;
        const double w = k2 * k2 / (denom * denom);  // Geman-McClure weight
        h += w * jac * jac.transpose();
        g += w * residual * jac;
        ++pairs;
        squared += residual * residual;
      }
      result.pairs = pairs;
      result.rms_residual = std::sqrt(ratioOrZero(squared, pairs));
      if (pairs < 6) break;
      const Eigen::Matrix<double, 6, 1> x = h.ldlt().solve(-g);
      if (!x.allFinite()) break;
      result.source_to_target = increment(x) * result.source_to_target;
      if (x.head<3>().norm() < 1e-6 && x.tail<3>().norm() < 1e-5) break;
    }
  }
  return result;
}

}  // namespace lps

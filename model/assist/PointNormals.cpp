#include "model/assist/PointNormals.h"

#include <Eigen/Eigenvalues>

namespace lps {

std::vector<Eigen::Vector3f> pointNormals(const PointGrid& grid, float radius,
                                          std::size_t neighbours) {
  const std::vector<Eigen::Vector3f>& points = grid.points();
  std::vector<Eigen::Vector3f> normals(points.size(), Eigen::Vector3f::Zero());
  std::vector<std::pair<float, uint32_t>> near;
  for (std::size_t i = 0; i < points.size(); ++i) {
    grid.nearestK(points[i], neighbours, radius, near);
    if (near.size() < 5) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& [d2, j] : near) mean += points[j].cast<double>();
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& [d2, j] : near) {
      const Eigen::Vector3d d = points[j].cast<double>() - mean;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d values = eig.eigenvalues();  // ascending
    // Two small eigenvalues: a line, whose normal is not defined.
    if (values(1) < 1e-6 || values(0) > 0.3 * values(1)) continue;
    normals[i] = eig.eigenvectors().col(0).cast<float>();
  }
  return normals;
}

}  // namespace lps

#pragma once
// Surface normals of points from the PCA of their neighbours within a radius.

#include <Eigen/Core>
#include <vector>

#include "model/assist/PointGrid.h"

namespace lps {

// Unit normals of the grid's points from their `neighbours` nearest points within `radius`;
// zero where fewer than 5 lie there or the neighbourhood is a line rather than a surface.
std::vector<Eigen::Vector3f> pointNormals(const PointGrid& grid, float radius,
                                          std::size_t neighbours = 16);

}  // namespace lps

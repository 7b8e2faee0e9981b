#pragma once
// Surface normals of points from the PCA of their neighbours within a radius.

#include <Eigen/Core>
#include <vector>

#include "model/assist/PointGrid.h"

namespace lps {

// Unit normals of the grid's points; zero where fewer than `min_neighbours` lie within `radius`
// (<= the grid's cell) or the neighbourhood is a line rather than a surface.
std::vector<Eigen::Vector3f> pointNormals(const PointGrid& grid, float radius,
                                          std::size_t min_neighbours = 5);

}  // namespace lps

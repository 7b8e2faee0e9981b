#include "model/simulation/GroundMap.h"

#include <algorithm>
#include <cmath>

namespace lps {

uint16_t groundSemantic(GroundKind kind) {
  switch (kind) {
    case GroundKind::kRoad:
    case GroundKind::kLaneMarking:
      return 40;
    case GroundKind::kParking:
      return 44;
    case GroundKind::kSidewalk:
      return 48;
    case GroundKind::kOtherGround:
      return 49;
    case GroundKind::kTerrain:
      return 72;
  }
  return 72;
}

Material groundMaterial(GroundKind kind) {
  switch (kind) {
    case GroundKind::kRoad:
      return Material::kAsphalt;
    case GroundKind::kLaneMarking:
      return Material::kLaneMarking;
    case GroundKind::kParking:
      return Material::kParkingAsphalt;
    case GroundKind::kSidewalk:
      return Material::kPavement;
    case GroundKind::kOtherGround:
      return Material::kGravel;
    case GroundKind::kTerrain:
      return Material::kGrass;
  }
  return Material::kGrass;
}

GroundMap::GroundMap(double min_x, double min_y, double max_x, double max_y, double cell_size)
    : min_x_(min_x), min_y_(min_y), cell_(cell_size) {
  columns_ = std::max(1, static_cast<int>(std::ceil((max_x - min_x) / cell_size)));
  rows_ = std::max(1, static_cast<int>(std::ceil((max_y - min_y) / cell_size)));
  cells_.assign(static_cast<std::size_t>(columns_) * rows_, GroundKind::kTerrain);
}

GroundKind GroundMap::at(double x, double y) const {
  const int c = static_cast<int>(std::floor((x - min_x_) / cell_));
  const int r = static_cast<int>(std::floor((y - min_y_) / cell_));
  if (c < 0 || r < 0 || c >= columns_ || r >= rows_) return GroundKind::kTerrain;
  return cells_[static_cast<std::size_t>(r) * columns_ + c];
}

void GroundMap::paint(double x0, double y0, double x1, double y1, GroundKind kind) {
  // Cell i covers [min + i*cell, min + (i+1)*cell); its centre is inside [x0, x1] when
  // i >= (x0 - min)/cell - 0.5.
  const int c0 = std::max(0, static_cast<int>(std::ceil((x0 - min_x_) / cell_ - 0.5)));
  const int c1 = std::min(columns_ - 1, static_cast<int>(std::floor((x1 - min_x_) / cell_ - 0.5)));
  const int r0 = std::max(0, static_cast<int>(std::ceil((y0 - min_y_) / cell_ - 0.5)));
  const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor((y1 - min_y_) / cell_ - 0.5)));
  if (c0 > c1 || r0 > r1) return;
  for (int r = r0; r <= r1; ++r) {
    std::fill(cells_.begin() + static_cast<std::ptrdiff_t>(r) * columns_ + c0,
              cells_.begin() + static_cast<std::ptrdiff_t>(r) * columns_ + c1 + 1, kind);
  }
}

}  // namespace lps

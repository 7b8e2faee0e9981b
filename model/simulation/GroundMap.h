#pragma once
// The flat ground (z = 0) of a simulated scene as a raster of surface kinds: road, lane
// markings, parking, sidewalk, other ground and terrain. Outside the raster is terrain.

#include <cstdint>
#include <vector>

#include "model/simulation/SurfaceMaterial.h"

namespace lps {

enum class GroundKind : uint8_t {
  kTerrain,
  kRoad,
  kLaneMarking,
  kParking,
  kSidewalk,
  kOtherGround,
};

uint16_t groundSemantic(GroundKind kind);  // SemanticKITTI raw id
Material groundMaterial(GroundKind kind);

class GroundMap {
 public:
  GroundMap() = default;
  GroundMap(double min_x, double min_y, double max_x, double max_y, double cell_size);

  GroundKind at(double x, double y) const;
  // Paints the cells whose centres fall in [x0, x1] x [y0, y1].
  void paint(double x0, double y0, double x1, double y1, GroundKind kind);

  double minX() const { return min_x_; }
  double minY() const { return min_y_; }
  double maxX() const { return min_x_ + columns_ * cell_; }
  double maxY() const { return min_y_ + rows_ * cell_; }

 private:
  double min_x_ = 0.0, min_y_ = 0.0, cell_ = 1.0;
  int columns_ = 0, rows_ = 0;
  std::vector<GroundKind> cells_;
};

}  // namespace lps

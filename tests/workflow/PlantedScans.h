#pragma once
// A small clean labelled scene (road, building, two cars) to plant single problems in, for the
// consistency check tests. Every blob is a dense grid, so only planted points are odd.

#include <cstdint>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"

namespace lps::test {

// Raw SemanticKITTI ids used below.
constexpr uint32_t kUnlabelledId = 0, kCarId = 10, kPersonId = 30, kRoadId = 40, kBuildingId = 50,
                   kVegetationId = 70, kMovingCarId = 252;

struct PlantedScan {
  Scan scan;
  PanopticLabels labels;

  // An nx x ny x nz grid of points `spacing` apart starting at (x, y, z); returns their indices.
  std::vector<uint32_t> addGrid(float x, float y, float z, int nx, int ny, int nz, float spacing,
                                uint32_t label) {
    std::vector<uint32_t> added;
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < ny; ++j) {
        for (int k = 0; k < nz; ++k) {
          added.push_back(static_cast<uint32_t>(scan.points.size()));
          scan.points.push_back({x + i * spacing, y + j * spacing, z + k * spacing, 0.5f});
          labels.values().push_back(label);
        }
      }
    }
    return added;
  }
  uint32_t addPoint(float x, float y, float z, uint32_t label) {
    return addGrid(x, y, z, 1, 1, 1, 0.f, label).front();
  }
  void relabel(const std::vector<uint32_t>& points, uint32_t label) {
    for (uint32_t p : points) labels.set(p, label);
  }
};

// Road 4 x 4 m (1600 points), a building wall (200), car 1 (5 x 4 x 3 = 60 points) and car 2
// (60 points) standing on the road.
inline PlantedScan cleanScene() {
  PlantedScan s;
  s.addGrid(0.f, 0.f, -1.7f, 40, 40, 1, 0.1f, PanopticLabels::compose(kRoadId, 0));
  s.addGrid(0.f, 5.f, -1.6f, 20, 1, 10, 0.1f, PanopticLabels::compose(kBuildingId, 0));
  s.addGrid(0.5f, 0.5f, -1.5f, 5, 4, 3, 0.1f, PanopticLabels::compose(kCarId, 1));
  s.addGrid(2.5f, 2.5f, -1.5f, 5, 4, 3, 0.1f, PanopticLabels::compose(kCarId, 2));
  return s;
}

}  // namespace lps::test

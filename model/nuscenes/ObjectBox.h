#pragma once
// Annotated 3D boxes of one nuScenes scan, in the LiDAR frame, read from a small JSON file
// (the devkit's sample_annotation tables are not available, so the caller exports the boxes):
//
//   [ {"token": "a1b2...", "class": 17, "center": [x, y, z], "size": [w, l, h], "yaw": 0.3},
//     {"token": "c3d4...", "class": "human.pedestrian.adult", ...} ]
//
// (or {"boxes": [...]}). `class` is a general class index (0..31) or its name; `size` is
// nuScenes' (width, length, height) in metres: length along the heading, width across it;
// `yaw` is the heading in radians about +z, measured from +x. `token` (the instance or
// annotation token) is optional and only reported back.

#include <cstdint>
#include <string>
#include <vector>

#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct ObjectBox {
  std::string token;
  uint32_t general_class = 0;
  double center[3] = {0.0, 0.0, 0.0};
  double width = 0.0, length = 0.0, height = 0.0;
  double yaw = 0.0;

  // Inside or on the surface, like the devkit's points_in_box.
  bool contains(const LidarPoint& p) const;
  // Squared half diagonal: no point farther than this from the centre is inside.
  double boundingRadiusSquared() const;
};

// Class names are looked up among the schema's raw names; numeric classes must be known to it.
Result<std::vector<ObjectBox>> parseObjectBoxes(const std::string& text, const std::string& origin,
                                                const LabelSchema& schema);
Result<std::vector<ObjectBox>> readObjectBoxes(const std::string& path, const LabelSchema& schema);

}  // namespace lps

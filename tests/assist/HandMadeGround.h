#pragma once
// Hand-made scenes for the geometric helpers: points on a polar pattern like a spinning LiDAR's,
// each tagged with what it is by construction, so that the expected answer is known.

#include <cmath>
#include <cstdint>
#include <vector>

#include "model/core/Scan.h"

namespace lps::test {

struct TaggedScene {
  Scan scan;
  std::vector<uint8_t> is_ground;  // by construction
};

inline void addPoint(TaggedScene& s, float x, float y, float z, bool ground) {
  s.scan.points.push_back({x, y, z, 0.f});
  s.is_ground.push_back(ground ? 1 : 0);
}

// Ground at height z = -sensor_height + slope * x, raised by `curb` where y > curb_y (a
// sidewalk beyond a curb), sampled on rings every `ring_step` m and every 0.5 degrees out to
// `max_range`. The curb's riser gets points too: they count as ground (the paper's sidewalk).
inline TaggedScene tiltedGroundWithCurb(float sensor_height = 1.73f, float slope = 0.05f,
                                        float curb = 0.15f, float curb_y = 5.f,
                                        float max_range = 50.f, float ring_step = 0.25f) {
  TaggedScene s;
  const float pi = 3.14159265f;
  const auto height = [&](float x, float y) {
    return -sensor_height + slope * x + (y > curb_y ? curb : 0.f);
  };
  for (float r = 3.f; r < max_range; r += ring_step) {
    for (int k = 0; k < 720; ++k) {
      const float a = k * 2 * pi / 720;
      const float x = r * std::cos(a), y = r * std::sin(a);
      addPoint(s, x, y, height(x, y), true);
    }
  }
  for (float x = -max_range; x < max_range; x += 0.1f) {
    for (float z = 0.02f; z < curb; z += 0.04f) addPoint(s, x, curb_y, height(x, 0) + z, true);
  }
  return s;
}

// A solid box's surface points (every `step` m), tagged as not ground.
inline void addBox(TaggedScene& s, float x0, float y0, float z0, float x1, float y1, float z1,
                   float step = 0.1f) {
  for (float x = x0; x <= x1 + 1e-4f; x += step) {
    for (float y = y0; y <= y1 + 1e-4f; y += step) {
      for (float z = z0; z <= z1 + 1e-4f; z += step) {
        const bool surface = x - x0 < step / 2 || x1 - x < step / 2 || y - y0 < step / 2 ||
                             y1 - y < step / 2 || z - z0 < step / 2 || z1 - z < step / 2;
        if (surface) addPoint(s, x, y, z, false);
      }
    }
  }
}

}  // namespace lps::test

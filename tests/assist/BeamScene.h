#pragma once
// A hand-made scene seen by a spinning 64-beam LiDAR: rays cast from the sensor at fixed
// elevation and azimuth steps against a tilted ground with a curb and upright boxes (walls,
// car bodies), each point tagged with what it hit and with its beam and azimuth, so that the
// laser geometry (which beam lies above which) is known by construction.

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "model/core/Scan.h"

namespace lps::test {

struct Box {
  float x0, y0, z0, x1, y1, z1;
};

struct BeamScene {
  // Ground z = -sensor_height + slope * x, raised by `curb` where y > curb_y.
  float sensor_height = 1.73f;
  float slope = 0.03f;
  float curb = 0.15f;
  float curb_y = 6.f;
  float max_range = 60.f;
  int beams = 64;
  float top_degrees = 2.f, bottom_degrees = -24.8f;
  int azimuths = 1440;
  std::vector<Box> boxes;

  float groundHeight(float x, float y) const {
    return -sensor_height + slope * x + (y > curb_y ? curb : 0.f);
  }
};

struct BeamHit {
  LidarPoint point;
  int beam = 0;     // 0 = the top beam
  int azimuth = 0;  // step index
  int box = -1;     // -1: the ground (the curb's riser included)
};

// Nearest positive ray parameter of the slab test, infinity when the ray misses the box.
inline float rayBox(const float d[3], const Box& b) {
  const float lo[3] = {b.x0, b.y0, b.z0}, hi[3] = {b.x1, b.y1, b.z1};
  float near = 0.f, far = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-9f) {
      if (lo[k] > 0.f || hi[k] < 0.f) return std::numeric_limits<float>::infinity();
      continue;
    }
    float t0 = lo[k] / d[k], t1 = hi[k] / d[k];
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
  }
  return near <= far && near > 0.f ? near : std::numeric_limits<float>::infinity();
}

// Nearest hit of the ground (both levels and the riser between them).
inline float rayGround(const float d[3], const BeamScene& s) {
  float best = std::numeric_limits<float>::infinity();
  for (int level = 0; level < 2; ++level) {
    const float a = -s.sensor_height + (level ? s.curb : 0.f);
    const float denom = d[2] - s.slope * d[0];
    if (denom >= 0.f) continue;
    const float t = a / denom;
    const float y = t * d[1];
    if ((level == 1) == (y > s.curb_y)) best = std::min(best, t);
  }
  if (d[1] > 1e-6f) {  // the riser, y = curb_y between the two levels
    const float t = s.curb_y / d[1];
    const float z = t * d[2], low = s.groundHeight(t * d[0], s.curb_y - 1e-3f);
    if (z >= low && z <= low + s.curb) best = std::min(best, t);
  }
  return best;
}

// Beam after beam from the top, azimuths in increasing yaw, as a KITTI file holds them.
inline std::vector<BeamHit> castBeams(const BeamScene& s) {
  std::vector<BeamHit> hits;
  const float pi = 3.14159265f;
  for (int beam = 0; beam < s.beams; ++beam) {
    const float e =
        (s.top_degrees + (s.bottom_degrees - s.top_degrees) * beam / (s.beams - 1)) * pi / 180.f;
    for (int k = 0; k < s.azimuths; ++k) {
      const float a = (k + 0.5f) * 2 * pi / s.azimuths;
      const float d[3] = {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
      float t = rayGround(d, s);
      int box = -1;
      for (std::size_t b = 0; b < s.boxes.size(); ++b) {
        const float tb = rayBox(d, s.boxes[b]);
        if (tb < t) {
          t = tb;
          box = static_cast<int>(b);
        }
      }
      if (!(t * std::cos(e) < s.max_range)) continue;
      BeamHit h;
      h.point = {t * d[0], t * d[1], t * d[2], 0.f};
      h.beam = beam;
      h.azimuth = k;
      h.box = box;
      hits.push_back(h);
    }
  }
  return hits;
}

inline Scan scanOf(const std::vector<BeamHit>& hits, bool with_rings) {
  Scan scan;
  for (const BeamHit& h : hits) {
    scan.points.push_back(h.point);
    if (with_rings) scan.rings.push_back(static_cast<uint16_t>(h.beam));
  }
  return scan;
}

}  // namespace lps::test

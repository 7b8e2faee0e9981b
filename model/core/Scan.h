#pragma once
// One LiDAR sweep as read from disk, points in file order.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lps {

// Same memory layout as a KITTI .bin record: x, y, z, remission.
struct LidarPoint {
  float x = 0.f;
  float y = 0.f;
  float z = 0.f;
  float intensity = 0.f;

  bool isFinite() const {
    return std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(intensity);
  }
  float range() const { return std::sqrt(x * x + y * y + z * z); }
};
static_assert(sizeof(LidarPoint) == 16, "LidarPoint must match the KITTI record");

// Which sensor produced a scan, as far as the file tells.
enum class SensorHint { kUnknown, kHdl64, kNuScenes32 };

struct Scan {
  std::vector<LidarPoint> points;
  std::vector<uint16_t> rings;  // laser index per point; empty when the format has none
  std::string source_path;
  SensorHint sensor = SensorHint::kUnknown;

  std::size_t size() const { return points.size(); }
  bool hasRings() const { return !rings.empty() && rings.size() == points.size(); }
  std::size_t countNonFinite() const {
    std::size_t n = 0;
    for (const auto& p : points) n += p.isFinite() ? 0 : 1;
    return n;
  }
};

}  // namespace lps

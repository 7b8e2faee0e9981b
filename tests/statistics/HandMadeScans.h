#pragma once
// Small labelled scans whose figures are worked out by hand (see handWorkedScans) or by brute
// force in the tests, and a helper that writes them as a SemanticKITTI-layout dataset.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"
#include "model/io/LabelFile.h"
#include "tests/support/RequireOk.h"
#include "tests/support/ScanFiles.h"

namespace lps::test {

constexpr double kPi = 3.14159265358979323846;

struct LabelledScan {
  std::vector<LidarPoint> points;
  std::vector<uint32_t> labels;

  Scan scan() const {
    Scan s;
    s.points = points;
    return s;
  }
  PanopticLabels panoptic() const { return PanopticLabels(labels); }
};

// A point at `yaw_degrees` (0..360, counter-clockwise from +x, the order KITTI rows run in) with
// 3D range `range` and height `z`.
inline LidarPoint pointAt(double yaw_degrees, double range, double z, float remission) {
  const double phi = (yaw_degrees > 180.0 ? yaw_degrees - 360.0 : yaw_degrees) * kPi / 180.0;
  const double horizontal = std::sqrt(range * range - z * z);
  return LidarPoint{static_cast<float>(horizontal * std::cos(phi)),
                    static_cast<float>(horizontal * std::sin(phi)), static_cast<float>(z),
                    remission};
}

// Raw SemanticKITTI ids used below.
constexpr uint32_t kUnlabelled = 0, kCar = 10, kPerson = 30, kRoad = 40, kBuilding = 50,
                   kMovingCar = 252, kUnknownId = 999;

inline void add(LabelledScan& s, double yaw, double range, double z, float remission,
                uint32_t semantic, uint32_t instance = 0) {
  s.points.push_back(pointAt(yaw, range, z, remission));
  s.labels.push_back(PanopticLabels::compose(semantic, instance));
}

// Two scans, 11 points. A new unfolded row starts where yaw drops from ~350 to ~10 degrees.
// Scan 0: row 0 = yaw 10, 20, 20 (one pixel, two points), 350 -> 3 pixels; row 1 = yaw 5, 100,
//         200, 355 -> 4 pixels; row 2 = yaw 30 -> 1 pixel.
// Scan 1: row 0 = yaw 10, 350 -> 2 pixels.
// Classes (learning map): car 4 (moving-car counts as car), road 3, person 1, building 1,
// unlabeled 2 (one of them an id the map lacks). Remission exactly 0: 3 points.
inline std::vector<LabelledScan> handWorkedScans() {
  LabelledScan a;
  add(a, 10, 5.0, -1.0, 0.5f, kCar, 1);
  add(a, 20, 6.0, -1.5, 0.3f, kCar, 1);
  add(a, 20, 10.0, -1.2, 0.0f, kMovingCar, 2);
  add(a, 350, 8.0, -1.7, 0.2f, kRoad);
  add(a, 5, 12.0, -1.73, 0.1f, kRoad);
  add(a, 100, 4.0, -0.5, 0.0f, kPerson, 3);
  add(a, 200, 20.0, 2.0, 0.4f, kBuilding);
  add(a, 355, 15.0, 1.0, 0.05f, kUnlabelled);
  add(a, 30, 3.0, 0.5, 0.0f, kUnknownId);
  LabelledScan b;
  add(b, 10, 7.0, -1.0, 0.6f, kCar, 7);
  add(b, 350, 9.0, -1.7, 0.25f, kRoad);
  return {a, b};
}

// DATASET/sequences/<sequence>/{velodyne,labels}/NNNNNN.{bin,label}.
inline void writeDataset(const std::string& root, const std::string& sequence,
                         const std::vector<LabelledScan>& scans) {
  const std::filesystem::path folder = std::filesystem::path(root) / "sequences" / sequence;
  std::filesystem::create_directories(folder / "velodyne");
  std::filesystem::create_directories(folder / "labels");
  for (std::size_t i = 0; i < scans.size(); ++i) {
    char frame[32];
    std::snprintf(frame, sizeof frame, "%06zu", i);
    writeKittiBin((folder / "velodyne" / (std::string(frame) + ".bin")).string(), scans[i].points);
    requireOk(writeLabelFile((folder / "labels" / (std::string(frame) + ".label")).string(),
                             scans[i].panoptic()));
  }
}

}  // namespace lps::test

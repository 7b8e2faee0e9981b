#include "model/simulation/SequenceSimulator.h"

#include <Eigen/LU>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "model/simulation/SimRandom.h"

namespace lps {
namespace {

Eigen::Matrix4d groundPoseMatrix(const GroundPose& p, double height) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  const double c = std::cos(p.heading), s = std::sin(p.heading);
  m(0, 0) = c;
  m(0, 1) = -s;
  m(1, 0) = s;
  m(1, 1) = c;
  m(0, 3) = p.x;
  m(1, 3) = p.y;
  m(2, 3) = height;
  return m;
}

// Twelve numbers of the top 3x4 block, row-major, as KITTI writes them.
std::string row34(const Eigen::Matrix4d& m) {
  std::string out;
  char buffer[32];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      std::snprintf(buffer, sizeof buffer, "%.9e", m(r, c));
      if (!out.empty()) out += ' ';
      out += buffer;
    }
  }
  return out;
}

std::string frameName(int index) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%06d", index);
  return buffer;
}

Status writeText(const std::string& path, const std::string& text) {
  return writeFileAtomically(path, text.data(), text.size());
}

std::string calibText() {
  // Rectified pinhole cameras like KITTI's (focal length 718.856, 0.54 m stereo baseline).
  const double f = 718.856, cx = 607.1928, cy = 185.2157, baseline = 0.54;
  std::string out;
  for (int cam = 0; cam < 4; ++cam) {
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    p(0, 0) = p(1, 1) = f;
    p(0, 2) = cx;
    p(1, 2) = cy;
    p(2, 2) = 1.0;
    p(0, 3) = cam % 2 == 0 ? 0.0 : -f * baseline;
    out += "P" + std::to_string(cam) + ": " + row34(p) + "\n";
  }
  out += "Tr: " + row34(simulatedVeloToCamera()) + "\n";
  return out;
}

}  // namespace

Eigen::Matrix4d simulatedVeloToCamera() {
  // Camera axes: x right = -velo y, y down = -velo z, z forward = velo x; the camera sits 0.27 m
  // ahead of and 0.08 m below the Velodyne.
  Eigen::Matrix4d tr = Eigen::Matrix4d::Identity();
  tr.block<3, 3>(0, 0) << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  tr.block<3, 1>(0, 3) << 0.0, -0.08, -0.27;
  return tr;
}

SequenceSimulator::SequenceSimulator(const SequenceSimulationOptions& options, int number)
    : options_(options), sequence_seed_(combineSeeds(options.seed, static_cast<uint64_t>(number))) {
  StreetSceneOptions scene = options_.scene;
  const double duration = options_.scans / options_.sensor.rotation_hz;
  scene.routeLength(std::max(1.0, options_.ego_speed * duration)).egoSpeed(options_.ego_speed);
  scene_ = std::make_shared<const SimulatedScene>(generateStreetScene(sequence_seed_, scene));
  static_caster_ = std::make_shared<const RayCaster>(scene_->static_parts, &scene_->ground,
                                                     RayCasterOptions(), &scene_->relief);
}

GroundPose SequenceSimulator::egoPose(int index) const {
  GroundPose start;
  start.x = scene_->ego_start.x();
  start.y = scene_->ego_start.y();
  start.heading = scene_->ego_heading;
  return start.advanced(options_.ego_speed, options_.ego_yaw_rate,
                        index / options_.sensor.rotation_hz);
}

SimulatedScan SequenceSimulator::simulateScan(int index) const {
  const double time = index / options_.sensor.rotation_hz;
  // Eight time slices per sweep: a thing at 15 m/s moves 19 cm within one.
  const MovingSceneTarget target(*static_caster_, *scene_, time, 1.0 / options_.sensor.rotation_hz,
                                 8);
  const SweepOptions sweep = SweepOptions()
                                 .setSpeed(options_.ego_speed)
                                 .yawRate(options_.ego_yaw_rate)
                                 .motionCorrection(options_.motion_correction);
  return simulateSweep(target, options_.sensor, egoPose(index), sweep,
                       combineSeeds(sequence_seed_, 0x5CA0'0000ull + static_cast<uint64_t>(index)));
}

Eigen::Matrix4d SequenceSimulator::lidarPose(int index) const {
  const double h = options_.sensor.mount_height;
  const GroundPose first = egoPose(0), now = egoPose(index);
  const GroundRelief& relief = scene_->relief;
  // The sensor rises and falls with the street's grade (its small pitch and roll are ignored).
  return groundPoseMatrix(first, relief.height(first.x, first.y) + h).inverse() *
         groundPoseMatrix(now, relief.height(now.x, now.y) + h);
}

Result<SequenceWriteStats> writeSimulatedSequence(const SequenceSimulator& simulator,
                                                  const std::string& folder, int threads) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const char* sub : {"velodyne", "labels"}) {
    fs::create_directories(fs::path(folder) / sub, ec);
    if (ec) return badInput(folder + "/" + sub + ": cannot create folder (" + ec.message() + ")");
  }
  const int n = simulator.scanCount();
  std::vector<SequenceWriteStats> per_scan(n);
  std::vector<Status> failures(n);
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i = next++; i < n; i = next++) {
      const SimulatedScan s = simulator.simulateScan(i);
      const std::string name = frameName(i);
      Status st = writeFileAtomically(folder + "/velodyne/" + name + ".bin", s.scan.points.data(),
                                      s.scan.points.size() * sizeof(LidarPoint));
      if (st) st = writeLabelFile(folder + "/labels/" + name + ".label", s.labels);
      failures[i] = st;
      per_scan[i].scans = 1;
      per_scan[i].points = s.scan.size();
      for (uint32_t v : s.labels.values())
        ++per_scan[i].semantic_counts[PanopticLabels::semanticOf(v)];
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  SequenceWriteStats total;
  for (int i = 0; i < n; ++i) {
    if (!failures[i]) return failures[i].error();
    total.scans += per_scan[i].scans;
    total.points += per_scan[i].points;
    for (const auto& [id, count] : per_scan[i].semantic_counts) total.semantic_counts[id] += count;
  }
  // poses.txt holds camera poses: P_cam = Tr * P_lidar * Tr^-1 (SensorPoses.h undoes this).
  const Eigen::Matrix4d tr = simulatedVeloToCamera();
  std::string poses;
  for (int i = 0; i < n; ++i) poses += row34(tr * simulator.lidarPose(i) * tr.inverse()) + "\n";
  Status st = writeText(folder + "/poses.txt", poses);
  if (st) st = writeText(folder + "/calib.txt", calibText());
  if (!st) return st.error();
  return total;
}

}  // namespace lps

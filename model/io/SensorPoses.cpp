#include "model/io/SensorPoses.h"

#include <Eigen/LU>
#include <fstream>
#include <sstream>

namespace lps {
namespace {

// Twelve numbers of a 3x4 row-major matrix -> homogeneous 4x4.
bool parseRow34(std::istringstream& in, Eigen::Matrix4d& m) {
  m.setIdentity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      if (!(in >> m(r, c))) return false;
    }
  }
  return true;
}

}  // namespace

Result<Poses> readPoses(const std::string& path) {
  std::ifstream in(path);
  if (!in) return badInput(path + ": cannot open poses file");
  Poses poses;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    Eigen::Matrix4d m;
    std::string rest;
    if (!parseRow34(fields, m) || (fields >> rest)) {
      return badInput(path + ": line " + std::to_string(number) +
                      " is not 12 numbers (a 3x4 row-major pose)");
    }
    poses.push_back(m);
  }
  return poses;
}

Result<Eigen::Matrix4d> readVeloToCamera(const std::string& path) {
  std::ifstream in(path);
  if (!in) return badInput(path + ": cannot open calibration file");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Tr:", 0) != 0) continue;
    std::istringstream fields(line.substr(3));
    Eigen::Matrix4d m;
    if (!parseRow34(fields, m)) return badInput(path + ": 'Tr:' is not 12 numbers");
    return m;
  }
  return Eigen::Matrix4d::Identity().eval();
}

Poses cameraPosesToLidar(const Poses& camera_poses, const Eigen::Matrix4d& velo_to_cam) {
  const Eigen::Matrix4d inv = velo_to_cam.inverse();
  Poses out;
  out.reserve(camera_poses.size());
  for (const auto& p : camera_poses) out.push_back(inv * p * velo_to_cam);
  return out;
}

}  // namespace lps

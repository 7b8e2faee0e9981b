#pragma once
// Readers for the point cloud files LPS Studio opens: KITTI .bin, nuScenes .pcd.bin, PCD.

#include <string>

#include "model/core/Result.h"
#include "model/core/Scan.h"

namespace lps {

enum class PointCloudFormat { kAuto, kKittiBin, kNuScenesBin, kPcd };

// float32 x, y, z, remission; 16 bytes per point.
Result<Scan> readKittiBin(const std::string& path);
// float32 x, y, z, intensity, ring; 20 bytes per point. Intensity is scaled from 0..255 to 0..1.
Result<Scan> readNuScenesBin(const std::string& path);
// PCD v0.7, DATA ascii or binary; fields x y z and intensity or rgb (intensity = red / 255).
// SIZE, TYPE and COUNT are checked per field, POINTS against the data's length before any
// memory is taken, and every ASCII value must be a number (nan and inf included).
Result<Scan> readPcd(const std::string& path);

// The same from the file's bytes in memory; `origin` names them in messages.
Result<Scan> parseKittiBin(const std::string& bytes, const std::string& origin);
Result<Scan> parseNuScenesBin(const std::string& bytes, const std::string& origin);
Result<Scan> parsePcd(const std::string& bytes, const std::string& origin);

// Picks the reader from the suffix (.pcd.bin -> nuScenes, .pcd -> PCD, else KITTI .bin).
PointCloudFormat detectPointCloudFormat(const std::string& path);
Result<Scan> readPointCloud(const std::string& path,
                            PointCloudFormat format = PointCloudFormat::kAuto);

}  // namespace lps

// nuScenes .pcd.bin scans: float32 x, y, z, intensity, ring records.

#include "model/io/PointCloudReaders.h"
#include "tests/fuzz/FuzzTarget.h"
#include "tests/fuzz/SeedData.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) {
  return outcomeOf(parseNuScenesBin(bytes, "fuzz.pcd.bin"));
}

std::vector<Seed> seeds() {
  std::vector<float> records;
  const std::vector<LidarPoint> points = ringPoints(20);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const LidarPoint& p = points[i];
    records.insert(records.end(), {p.x, p.y, p.z, 255.f * p.intensity, static_cast<float>(i % 32)});
  }
  return {{"ring20", bytesOf(records), {}}};
}

}  // namespace

LPS_FUZZ_TARGET(NuScenesPcdBin, parse, seeds)

}  // namespace lps::fuzz

#include "model/nuscenes/NuScenesLabels.h"

#include "model/nuscenes/LidarsegFile.h"
#include "model/nuscenes/PanopticNpz.h"

namespace lps {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

bool isNuScenesLabelPath(const std::string& path) {
  return endsWith(path, ".npz") || endsWith(path, "_lidarseg.bin");
}

Result<PanopticLabels> readNuScenesLabels(const std::string& path, std::size_t expected_points) {
  if (endsWith(path, ".npz")) return readPanopticNpz(path, expected_points);
  if (endsWith(path, "_lidarseg.bin")) return readLidarsegFile(path, expected_points);
  return badInput(path +
                  ": not a nuScenes label file name (expected *_panoptic.npz or "
                  "*_lidarseg.bin)");
}

}  // namespace lps

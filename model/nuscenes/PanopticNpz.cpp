#include "model/nuscenes/PanopticNpz.h"

#include <limits>

#include "model/io/AtomicFile.h"
#include "model/nuscenes/NpyArray.h"
#include "model/nuscenes/ZipArchive.h"

namespace lps {

Result<std::vector<uint16_t>> encodeNuScenesPanoptic(const PanopticLabels& labels) {
  std::vector<uint16_t> out(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const uint32_t semantic = labels.semantic(i), instance = labels.instance(i);
    if (instance > kNuScenesMaxInstance) {
      return badInput("point " + std::to_string(i) + " has instance " + std::to_string(instance) +
                      "; the nuScenes panoptic format allows at most " +
                      std::to_string(kNuScenesMaxInstance));
    }
    const uint64_t value = uint64_t{semantic} * kNuScenesPanopticDivisor + instance;
    if (value > std::numeric_limits<uint16_t>::max()) {
      return badInput("point " + std::to_string(i) + " has class " + std::to_string(semantic) +
                      ", too large for the uint16 nuScenes panoptic format");
    }
    out[i] = static_cast<uint16_t>(value);
  }
  return out;
}

Result<PanopticLabels> decodeNuScenesPanoptic(const std::vector<int64_t>& values) {
  PanopticLabels labels(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const int64_t v = values[i];
    if (v < 0 || v > std::numeric_limits<uint16_t>::max()) {
      return badInput("point " + std::to_string(i) + " has panoptic value " + std::to_string(v) +
                      ", outside the uint16 range of the nuScenes panoptic format");
    }
    const auto u = static_cast<uint32_t>(v);
    labels.set(i, u / kNuScenesPanopticDivisor, u % kNuScenesPanopticDivisor);
  }
  return labels;
}

Result<PanopticLabels> readPanopticNpz(const std::string& path, std::size_t expected_points) {
  auto archive = readWholeFile(path);
  if (!archive) return archive.error();
  auto member = readZipMember(*archive, kNuScenesPanopticMember, path);
  if (!member) return member.error();
  auto array = decodeNpy(*member, path + " (" + kNuScenesPanopticMember + ")");
  if (!array) return array.error();
  std::size_t non_unit_dims = 0;
  for (std::size_t d : array->shape) non_unit_dims += d > 1 ? 1 : 0;
  if (array->shape.empty() || non_unit_dims > 1) {
    return badInput(path + ": " + kNuScenesPanopticMember +
                    " must be a one-dimensional array of per-point labels");
  }
  if (expected_points != 0 && array->values.size() != expected_points) {
    return badInput(path + ": holds " + std::to_string(array->values.size()) +
                    " labels but the scan has " + std::to_string(expected_points) + " points");
  }
  auto labels = decodeNuScenesPanoptic(array->values);
  if (!labels) return badInput(path + ": " + labels.message());
  return labels;
}

Status writePanopticNpz(const std::string& path, const PanopticLabels& labels) {
  auto values = encodeNuScenesPanoptic(labels);
  if (!values) return badInput("cannot write " + path + ": " + values.message());
  auto archive = buildZipArchive({{kNuScenesPanopticMember, encodeNpyUint16(*values)}});
  if (!archive) return archive.error();
  return writeFileAtomically(path, archive->data(), archive->size());
}

}  // namespace lps

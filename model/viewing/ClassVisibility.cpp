#include "model/viewing/ClassVisibility.h"

#include <string>

namespace lps {

std::set<uint32_t> groundRawClasses(const LabelSchema& schema) {
  static const std::set<std::string> ground_names = {
      "road", "parking", "sidewalk", "other-ground", "terrain", "driveable_surface", "other_flat"};
  std::set<uint32_t> out;
  for (const auto& [raw, name] : schema.rawNames()) {
    const int learning = schema.toLearning(raw);
    const std::string learning_name = learning >= 0 ? schema.learningName(learning) : name;
    if (ground_names.count(learning_name) || ground_names.count(name)) out.insert(raw);
  }
  return out;
}

std::map<uint32_t, std::size_t> countPointsPerClass(const PanopticLabels& labels) {
  std::map<uint32_t, std::size_t> counts;
  for (std::size_t i = 0; i < labels.size(); ++i) ++counts[labels.semantic(i)];
  return counts;
}

void ClassVisibility::setClassVisible(uint32_t raw, bool visible) {
  if (visible) {
    hidden_.erase(raw);
  } else {
    hidden_.insert(raw);
  }
}

void ClassVisibility::showAll() {
  hidden_.clear();
  ground_hidden_ = false;
}

bool ClassVisibility::isVisible(uint32_t raw) const {
  if (hidden_.count(raw)) return false;
  return !(ground_hidden_ && ground_.count(raw));
}

std::vector<uint8_t> ClassVisibility::visiblePoints(const PanopticLabels* labels,
                                                    std::size_t point_count) const {
  std::vector<uint8_t> out(point_count, 1);
  if (!labels || labels->size() != point_count || hidesNothing()) return out;
  for (std::size_t i = 0; i < point_count; ++i) out[i] = isVisible(labels->semantic(i)) ? 1 : 0;
  return out;
}

}  // namespace lps

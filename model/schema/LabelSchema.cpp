#include "model/schema/LabelSchema.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace lps {
namespace {

// REFERENCE.md: the 8 SemanticKITTI thing classes, used when a schema file has no `things` key.
const std::set<std::string>& semanticKittiThingNames() {
  static const std::set<std::string> names = {"car",       "bicycle",       "motorcycle",
                                              "truck",     "other-vehicle", "person",
                                              "bicyclist", "motorcyclist"};
  return names;
}

// Learning ids index per-class tables; SemanticKITTI has 20, nuScenes 17.
constexpr int kMaxLearningId = 1023;

Error schemaError(const std::string& origin, const std::string& what) {
  return badInput("label schema " + origin + ": " + what);
}

}  // namespace

Result<LabelSchema> LabelSchema::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return badInput("label schema " + path + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path);
}

Result<LabelSchema> LabelSchema::parse(const std::string& yaml_text, const std::string& origin) {
  LabelSchema s;
  s.origin_ = origin;
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return schemaError(origin, std::string("YAML syntax error: ") + e.what());
  }
  // Subscripting a scalar or sequence node throws, so the top level is checked first.
  if (!root.IsMap()) return schemaError(origin, "the file is not a YAML map of schema keys");
  try {
    for (const char* key : {"labels", "color_map", "learning_map", "learning_map_inv"}) {
      if (!root[key] || !root[key].IsMap()) {
        return schemaError(origin, std::string("missing map '") + key + "'");
      }
    }
    s.name_ = root["name"] ? root["name"].as<std::string>() : std::string("semantic-kitti");
    for (const auto& kv : root["labels"]) {
      s.names_[kv.first.as<uint32_t>()] = kv.second.as<std::string>();
    }
    for (const auto& kv : root["color_map"]) {
      const auto bgr = kv.second.as<std::vector<int>>();
      if (bgr.size() != 3) return schemaError(origin, "color_map entry is not [b, g, r]");
      for (int v : bgr) {
        if (v < 0 || v > 255) return schemaError(origin, "color_map value outside 0..255");
      }
      s.colours_[kv.first.as<uint32_t>()] = Rgb{
          static_cast<uint8_t>(bgr[2]), static_cast<uint8_t>(bgr[1]), static_cast<uint8_t>(bgr[0])};
    }
    if (root["content"]) {
      for (const auto& kv : root["content"]) {
        s.content_[kv.first.as<uint32_t>()] = kv.second.as<double>();
      }
    }
    int max_learning = -1;
    for (const auto& kv : root["learning_map"]) {
      const int l = kv.second.as<int>();
      if (l < 0 || l > kMaxLearningId) {
        return schemaError(origin, "learning id " + std::to_string(l) +
                                       " in learning_map is outside 0.." +
                                       std::to_string(kMaxLearningId));
      }
      s.learning_map_[kv.first.as<uint32_t>()] = l;
      max_learning = std::max(max_learning, l);
    }
    std::map<int, uint32_t> inv;
    for (const auto& kv : root["learning_map_inv"]) {
      const int l = kv.first.as<int>();
      if (l < 0 || l > kMaxLearningId) {
        return schemaError(origin, "learning id " + std::to_string(l) +
                                       " in learning_map_inv is outside 0.." +
                                       std::to_string(kMaxLearningId));
      }
      inv[l] = kv.second.as<uint32_t>();
    }
    const int n = std::max(max_learning + 1, inv.empty() ? 0 : inv.rbegin()->first + 1);
    s.learning_to_raw_.assign(n, 0);
    for (int l = 0; l < n; ++l) {
      if (!inv.count(l)) {
        return schemaError(origin,
                           "learning_map_inv has no entry for learning id " + std::to_string(l));
      }
      s.learning_to_raw_[l] = inv[l];
    }
    s.ignored_.assign(n, false);
    if (root["learning_ignore"]) {
      for (const auto& kv : root["learning_ignore"]) {
        const int l = kv.first.as<int>();
        if (l >= 0 && l < n) s.ignored_[l] = kv.second.as<bool>();
      }
    } else if (n > 0) {
      s.ignored_[0] = true;
    }
    s.thing_.assign(n, false);
    if (root["things"]) {
      for (const auto& t : root["things"]) {
        const int l = t.as<int>();
        if (l < 0 || l >= n) return schemaError(origin, "things lists unknown learning id");
        s.thing_[l] = true;
      }
    } else {
      for (int l = 0; l < n; ++l) {
        s.thing_[l] = semanticKittiThingNames().count(s.learningName(l)) > 0;
      }
    }
    if (root["split"]) {
      for (const auto& kv : root["split"]) {
        s.splits_[kv.first.as<std::string>()] = kv.second.as<std::vector<int>>();
      }
    }
  } catch (const YAML::Exception& e) {
    return schemaError(origin, std::string("unexpected value: ") + e.what());
  }
  s.lut_.assign(1 << 16, -1);
  for (const auto& [raw, l] : s.learning_map_) {
    if (raw < s.lut_.size()) s.lut_[raw] = static_cast<int16_t>(l);
  }
  return s;
}

std::string LabelSchema::rawName(uint32_t raw) const {
  auto it = names_.find(raw);
  return it == names_.end() ? "unknown-" + std::to_string(raw) : it->second;
}

Rgb LabelSchema::rawColour(uint32_t raw) const {
  auto it = colours_.find(raw);
  return it == colours_.end() ? Rgb{} : it->second;
}

uint32_t LabelSchema::toRaw(int learning) const {
  if (learning < 0 || learning >= numLearningClasses()) return 0;
  return learning_to_raw_[learning];
}

bool LabelSchema::isIgnored(int learning) const {
  return learning < 0 || learning >= numLearningClasses() || ignored_[learning];
}

bool LabelSchema::isThing(int learning) const {
  return learning >= 0 && learning < numLearningClasses() && thing_[learning];
}

std::string LabelSchema::learningName(int learning) const { return rawName(toRaw(learning)); }

std::vector<int> LabelSchema::evaluatedClasses() const {
  std::vector<int> out;
  for (int l = 0; l < numLearningClasses(); ++l) {
    if (!ignored_[l]) out.push_back(l);
  }
  return out;
}

std::vector<int> LabelSchema::thingClasses() const {
  std::vector<int> out;
  for (int l : evaluatedClasses()) {
    if (thing_[l]) out.push_back(l);
  }
  return out;
}

std::vector<int> LabelSchema::stuffClasses() const {
  std::vector<int> out;
  for (int l : evaluatedClasses()) {
    if (!thing_[l]) out.push_back(l);
  }
  return out;
}

bool LabelSchema::sameAs(const LabelSchema& o) const {
  return names_ == o.names_ && colours_ == o.colours_ && learning_map_ == o.learning_map_ &&
         learning_to_raw_ == o.learning_to_raw_ && ignored_ == o.ignored_ && thing_ == o.thing_;
}

}  // namespace lps

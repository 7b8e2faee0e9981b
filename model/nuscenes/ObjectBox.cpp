#include "model/nuscenes/ObjectBox.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "model/io/AtomicFile.h"

namespace lps {
namespace {

Error boxError(const std::string& origin, std::size_t index, const std::string& what) {
  return badInput(origin + ": box " + std::to_string(index) + ": " + what);
}

Result<uint32_t> classOf(const YAML::Node& node, const LabelSchema& schema,
                         const std::string& origin, std::size_t index) {
  const std::string text = node.as<std::string>();
  uint32_t id = 0;
  bool numeric = !text.empty();
  for (char c : text) numeric = numeric && c >= '0' && c <= '9';
  if (numeric && text.size() <= 5) {
    id = static_cast<uint32_t>(std::stoul(text));
    if (!schema.knowsRaw(id)) {
      return boxError(origin, index,
                      "class " + text + " is not a class of schema " + schema.name());
    }
    return id;
  }
  for (const auto& [raw, name] : schema.rawNames()) {
    if (name == text) return raw;
  }
  return boxError(origin, index,
                  "unknown class '" + text +
                      "' (expected a general class index "
                      "or a name such as vehicle.car)");
}

Result<std::vector<double>> numbers(const YAML::Node& box, const char* key, std::size_t count,
                                    const std::string& origin, std::size_t index) {
  const YAML::Node node = box[key];
  if (!node || !node.IsSequence() || node.size() != count) {
    return boxError(
        origin, index,
        std::string("'") + key + "' must be a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  for (const auto& v : node) {
    const double d = v.as<double>();
    if (!std::isfinite(d)) {
      return boxError(origin, index, std::string("'") + key + "' holds a non-finite number");
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace

bool ObjectBox::contains(const LidarPoint& p) const {
  const double dx = p.x - center[0], dy = p.y - center[1], dz = p.z - center[2];
  // Rotate the offset into the box frame: +x along the heading, +y to its left.
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double along = c * dx + s * dy;
  const double across = -s * dx + c * dy;
  return std::abs(along) <= length / 2 && std::abs(across) <= width / 2 &&
         std::abs(dz) <= height / 2;
}

double ObjectBox::boundingRadiusSquared() const {
  return 0.25 * (width * width + length * length + height * height);
}

Result<std::vector<ObjectBox>> parseObjectBoxes(const std::string& text, const std::string& origin,
                                                const LabelSchema& schema) {
  std::vector<ObjectBox> boxes;
  try {
    // JSON is a subset of YAML, so yaml-cpp reads the file (and YAML written the same way).
    YAML::Node root = YAML::Load(text);
    if (root.IsMap() && root["boxes"]) root = root["boxes"];
    if (root.IsNull()) return boxes;
    if (!root.IsSequence()) {
      return badInput(origin + ": expected a list of boxes (or {\"boxes\": [...]})");
    }
    for (std::size_t i = 0; i < root.size(); ++i) {
      const YAML::Node b = root[i];
      if (!b.IsMap()) return boxError(origin, i, "not an object");
      ObjectBox box;
      if (b["token"]) box.token = b["token"].as<std::string>();
      if (!b["class"]) return boxError(origin, i, "missing 'class'");
      auto cls = classOf(b["class"], schema, origin, i);
      if (!cls) return cls.error();
      box.general_class = *cls;
      auto center = numbers(b, "center", 3, origin, i);
      if (!center) return center.error();
      auto size = numbers(b, "size", 3, origin, i);
      if (!size) return size.error();
      for (int k = 0; k < 3; ++k) box.center[k] = (*center)[k];
      box.width = (*size)[0];
      box.length = (*size)[1];
      box.height = (*size)[2];
      if (box.width < 0 || box.length < 0 || box.height < 0) {
        return boxError(origin, i, "'size' must not be negative");
      }
      if (b["yaw"]) box.yaw = b["yaw"].as<double>();
      if (!std::isfinite(box.yaw)) return boxError(origin, i, "'yaw' is not finite");
      boxes.push_back(box);
    }
  } catch (const YAML::Exception& e) {
    return badInput(origin + ": cannot read the boxes: " + e.what());
  }
  return boxes;
}

Result<std::vector<ObjectBox>> readObjectBoxes(const std::string& path, const LabelSchema& schema) {
  auto text = readWholeFile(path);
  if (!text) return text.error();
  return parseObjectBoxes(*text, path, schema);
}

}  // namespace lps

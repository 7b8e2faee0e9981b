#pragma once
// A label schema in the semantic-kitti-api YAML format: raw ids, names, colours,
// the raw <-> learning id maps, ignored classes and which learning classes are things.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

class LabelSchema {
 public:
  // Reads a YAML file; `things` is optional (a list of learning ids). Without it the
  // thing classes are found by the SemanticKITTI names of REFERENCE.md.
  static Result<LabelSchema> load(const std::string& path);
  static Result<LabelSchema> parse(const std::string& yaml_text, const std::string& origin);

  const std::string& name() const { return name_; }
  const std::string& origin() const { return origin_; }

  // Raw ids.
  bool knowsRaw(uint32_t raw) const { return names_.count(raw) > 0; }
  const std::map<uint32_t, std::string>& rawNames() const { return names_; }
  std::string rawName(uint32_t raw) const;
  Rgb rawColour(uint32_t raw) const;  // black when unknown

  // Learning ids 0..numLearningClasses()-1; -1 for raw ids the learning_map does not know.
  int toLearning(uint32_t raw) const { return raw < lut_.size() ? lut_[raw] : -1; }
  uint32_t toRaw(int learning) const;
  int numLearningClasses() const { return static_cast<int>(learning_to_raw_.size()); }
  bool isIgnored(int learning) const;
  bool isThing(int learning) const;
  std::string learningName(int learning) const;
  Rgb learningColour(int learning) const { return rawColour(toRaw(learning)); }
  // Evaluated (not ignored) learning ids, ascending.
  std::vector<int> evaluatedClasses() const;
  std::vector<int> thingClasses() const;
  std::vector<int> stuffClasses() const;

  const std::map<uint32_t, int>& learningMap() const { return learning_map_; }
  const std::map<std::string, std::vector<int>>& splits() const { return splits_; }
  const std::map<uint32_t, double>& content() const { return content_; }

  // Same classes, names, colours, maps, ignore flags and things (name and origin aside).
  bool sameAs(const LabelSchema& other) const;

 private:
  std::string name_;
  std::string origin_;
  std::map<uint32_t, std::string> names_;
  std::map<uint32_t, Rgb> colours_;
  std::map<uint32_t, double> content_;
  std::map<uint32_t, int> learning_map_;
  std::vector<uint32_t> learning_to_raw_;
  std::vector<bool> ignored_;
  std::vector<bool> thing_;
  std::map<std::string, std::vector<int>> splits_;
  std::vector<int16_t> lut_;  // raw id -> learning id, -1 unknown (covers all 16-bit ids)
};

}  // namespace lps

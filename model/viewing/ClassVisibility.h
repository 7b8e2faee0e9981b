#pragma once
// Which classes the views draw: a show/hide flag per raw class and a "hide ground" switch.
// Points of hidden classes are left out of the 3D view and greyed out in the range image.

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/schema/LabelSchema.h"

namespace lps {

// Raw ids whose learning class is ground: road, parking, sidewalk, other-ground, terrain
// (SemanticKITTI) and driveable_surface, other_flat, sidewalk, terrain (nuScenes).
std::set<uint32_t> groundRawClasses(const LabelSchema& schema);

// Points per raw semantic id.
std::map<uint32_t, std::size_t> countPointsPerClass(const PanopticLabels& labels);

class ClassVisibility {
 public:
  ClassVisibility() = default;
  explicit ClassVisibility(std::set<uint32_t> ground_classes)
      : ground_(std::move(ground_classes)) {}

  void setClassVisible(uint32_t raw, bool visible);
  bool isClassShown(uint32_t raw) const { return hidden_.count(raw) == 0; }
  void setGroundHidden(bool hidden) { ground_hidden_ = hidden; }
  bool groundHidden() const { return ground_hidden_; }
  bool isGround(uint32_t raw) const { return ground_.count(raw) > 0; }
  void showAll();

  // Shown unless its class is hidden, or it is ground and ground is hidden.
  bool isVisible(uint32_t raw) const;
  bool hidesNothing() const { return hidden_.empty() && !ground_hidden_; }
  // One flag per point (1 = drawn); all 1 without labels.
  std::vector<uint8_t> visiblePoints(const PanopticLabels* labels, std::size_t point_count) const;

 private:
  std::set<uint32_t> hidden_;
  std::set<uint32_t> ground_;
  bool ground_hidden_ = false;
};

}  // namespace lps

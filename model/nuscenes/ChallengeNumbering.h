#pragma once
// Predictions in the nuScenes panoptic challenge format: each point's value is
// challenge class * 1000 + instance, where the challenge class is the schema's learning id
// (1..16, 0 ignored) and instances are renumbered 1..N per class across a whole scene (the
// same predicted instance keeps its number in every scan of the scene). Stuff and ignored
// points get instance 0; so does a thing point predicted without an instance.

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/schema/LabelSchema.h"

namespace lps {

class ChallengeNumbering {
 public:
  explicit ChallengeNumbering(LabelSchema schema);

  // Forgets the numbers given so far: call between scenes.
  void startScene();
  // Raw SemanticKITTI-style predictions (semantic = general class, instance << 16) to labels
  // with semantic = challenge class and instance = its scene-wide number. Fails on a class the
  // schema does not map or on more than 999 instances of one class in a scene.
  Result<PanopticLabels> convertScan(const PanopticLabels& predictions);

 private:
  LabelSchema schema_;
  std::map<std::pair<int, uint32_t>, uint32_t> numbers_;  // (class, predicted id) -> number
  std::vector<uint32_t> used_;                            // per class, numbers given
};

}  // namespace lps

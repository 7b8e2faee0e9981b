#include "model/nuscenes/ChallengeNumbering.h"

#include "model/nuscenes/PanopticNpz.h"

namespace lps {

ChallengeNumbering::ChallengeNumbering(LabelSchema schema)
    : schema_(std::move(schema)),
      used_(static_cast<std::size_t>(schema_.numLearningClasses()), 0) {}

void ChallengeNumbering::startScene() {
  numbers_.clear();
  used_.assign(used_.size(), 0);
}

Result<PanopticLabels> ChallengeNumbering::convertScan(const PanopticLabels& predictions) {
  PanopticLabels out(predictions.size());
  for (std::size_t i = 0; i < predictions.size(); ++i) {
    const uint32_t raw = predictions.semantic(i);
    const int cls = schema_.toLearning(raw);
    if (cls < 0) {
      return badInput("point " + std::to_string(i) + " has class " + std::to_string(raw) +
                      ", which schema " + schema_.name() + " does not map");
    }
    if (schema_.isIgnored(cls)) continue;  // 0: void
    const uint32_t predicted = predictions.instance(i);
    if (!schema_.isThing(cls) || predicted == 0) {
      out.set(i, static_cast<uint32_t>(cls), 0);
      continue;
    }
    auto [it, inserted] = numbers_.try_emplace({cls, predicted}, 0);
    if (inserted) {
      uint32_t& used = used_[static_cast<std::size_t>(cls)];
      if (used == kNuScenesMaxInstance) {
        return badInput("more than " + std::to_string(kNuScenesMaxInstance) + " instances of " +
                        schema_.learningName(cls) +
                        " in one scene; the challenge format cannot number them");
      }
      it->second = ++used;
    }
    out.set(i, static_cast<uint32_t>(cls), it->second);
  }
  return out;
}

}  // namespace lps

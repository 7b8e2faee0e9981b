#pragma once
// Per-point SemanticKITTI raw labels: semantic id in the low 16 bits, instance in the high 16.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace lps {

class PanopticLabels {
 public:
  PanopticLabels() = default;
  explicit PanopticLabels(std::size_t count, uint32_t value = 0) : values_(count, value) {}
  explicit PanopticLabels(std::vector<uint32_t> values) : values_(std::move(values)) {}

  static constexpr uint32_t compose(uint32_t semantic, uint32_t instance) {
    return (semantic & 0xFFFFu) | (instance << 16);
  }
  static constexpr uint32_t semanticOf(uint32_t value) { return value & 0xFFFFu; }
  static constexpr uint32_t instanceOf(uint32_t value) { return value >> 16; }

  std::size_t size() const { return values_.size(); }
  bool empty() const { return values_.empty(); }
  uint32_t raw(std::size_t i) const { return values_[i]; }
  uint32_t semantic(std::size_t i) const { return semanticOf(values_[i]); }
  uint32_t instance(std::size_t i) const { return instanceOf(values_[i]); }
  void set(std::size_t i, uint32_t value) { values_[i] = value; }
  void set(std::size_t i, uint32_t semantic, uint32_t instance) {
    values_[i] = compose(semantic, instance);
  }

  const std::vector<uint32_t>& values() const { return values_; }
  std::vector<uint32_t>& values() { return values_; }

  bool operator==(const PanopticLabels& other) const { return values_ == other.values_; }
  bool operator!=(const PanopticLabels& other) const { return !(*this == other); }

 private:
  std::vector<uint32_t> values_;
};

}  // namespace lps

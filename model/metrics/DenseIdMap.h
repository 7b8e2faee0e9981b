#pragma once
// Maps sparse 64-bit keys (segment and segment-pair ids) to dense indices 0, 1, 2, ... in order
// of first appearance. Open addressing with linear probing: a scan has only hundreds of distinct
// segments but 100k+ points, so lookups must be cheap.

#include <cstdint>
#include <vector>

namespace lps {

class DenseIdMap {
 public:
  explicit DenseIdMap(std::size_t expected_keys = 64) { rehash(capacityFor(expected_keys)); }

  // Index of `key`, inserting it with the next free index when new.
  uint32_t indexOf(uint64_t key) {
    std::size_t slot = slotOf(key);
    while (true) {
      Entry& e = table_[slot];
      if (e.index == kEmpty) {
        e.key = key;
        e.index = static_cast<uint32_t>(keys_.size());
        keys_.push_back(key);
        if (keys_.size() * 2 > table_.size()) rehash(table_.size() * 2);
        return static_cast<uint32_t>(keys_.size() - 1);
      }
      if (e.key == key) return e.index;
      slot = (slot + 1) & mask_;
    }
  }

  std::size_t size() const { return keys_.size(); }
  // Keys in index order.
  const std::vector<uint64_t>& keys() const { return keys_; }

 private:
  static constexpr uint32_t kEmpty = 0xFFFFFFFFu;
  struct Entry {
    uint64_t key = 0;
    uint32_t index = kEmpty;
  };

  static std::size_t capacityFor(std::size_t keys) {
    std::size_t c = 16;
    while (c < keys * 2) c *= 2;
    return c;
  }
  std::size_t slotOf(uint64_t key) const {
    // Fibonacci hashing spreads the structured keys (class << 32 | instance) over the table.
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
  }
  void rehash(std::size_t capacity) {
    table_.assign(capacity, Entry{});
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    for (uint32_t i = 0; i < keys_.size(); ++i) {
      std::size_t slot = slotOf(keys_[i]);
      while (table_[slot].index != kEmpty) slot = (slot + 1) & mask_;
      table_[slot] = Entry{keys_[i], i};
    }
  }

  std::vector<Entry> table_;
  std::vector<uint64_t> keys_;
  std::size_t mask_ = 0;
  int shift_ = 64;
};

}  // namespace lps

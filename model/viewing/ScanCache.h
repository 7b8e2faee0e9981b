#pragma once
// A bounded, least-recently-used cache of decoded scans, shared by the loader thread and the
// UI thread, so that memory stays bounded however far the user browses.

#include <cstddef>
#include <list>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "model/viewing/ViewedScan.h"

namespace lps {

class ScanCache {
 public:
  explicit ScanCache(std::size_t capacity = 8);

  // The scan stored under `key` (marked most recently used), or null.
  ViewedScanPtr find(const std::string& key);
  bool contains(const std::string& key) const;
  // Stores (or replaces) `scan`, dropping the least recently used entry beyond capacity.
  void insert(const std::string& key, ViewedScanPtr scan);
  void clear();

  std::size_t size() const;
  std::size_t capacity() const { return capacity_; }
  // Keys, most recently used first.
  std::vector<std::string> keys() const;

 private:
  using Entry = std::pair<std::string, ViewedScanPtr>;
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::list<Entry> order_;  // front = most recently used
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
};

}  // namespace lps

#include "model/viewing/ScanCache.h"

#include <algorithm>

namespace lps {

ScanCache::ScanCache(std::size_t capacity) : capacity_(std::max<std::size_t>(1, capacity)) {}

ViewedScanPtr ScanCache::find(const std::string& key) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = index_.find(key);
  if (it == index_.end()) return nullptr;
  order_.splice(order_.begin(), order_, it->second);
  return it->second->second;
}

bool ScanCache::contains(const std::string& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return index_.count(key) > 0;
}

void ScanCache::insert(const std::string& key, ViewedScanPtr scan) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = index_.find(key);
  if (it != index_.end()) {
    it->second->second = std::move(scan);
    order_.splice(order_.begin(), order_, it->second);
    return;
  }
  order_.emplace_front(key, std::move(scan));
  index_[key] = order_.begin();
  while (order_.size() > capacity_) {
    index_.erase(order_.back().first);
    order_.pop_back();
  }
}

void ScanCache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  order_.clear();
  index_.clear();
}

std::size_t ScanCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return order_.size();
}

std::vector<std::string> ScanCache::keys() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const Entry& e : order_) out.push_back(e.first);
  return out;
}

}  // namespace lps

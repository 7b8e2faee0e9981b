#include "model/annotation/AnnotationRegistry.h"

#include <algorithm>
#include <filesystem>
#include <utility>

namespace lps {

struct AnnotationRegistry::Listeners {
  std::vector<std::pair<int, RegistryListener>> list;
  int next_id = 1;
  void notify(const std::string& label_path, const DocumentChange& change) {
    const auto copy = list;  // a listener may remove itself
    for (const auto& [id, listener] : copy) listener(label_path, change);
  }
};

AnnotationRegistry::AnnotationRegistry() : listeners_(std::make_shared<Listeners>()) {}
AnnotationRegistry::~AnnotationRegistry() = default;

std::string AnnotationRegistry::keyOf(const std::string& label_path) {
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(label_path, ec);
  return (ec ? std::filesystem::path(label_path) : canonical).lexically_normal().string();
}

void AnnotationRegistry::prune() const {
  for (auto it = documents_.begin(); it != documents_.end();) {
    it = it->second.document.expired() ? documents_.erase(it) : std::next(it);
  }
}

std::shared_ptr<AnnotationDocument> AnnotationRegistry::find(const std::string& label_path) const {
  if (label_path.empty()) return nullptr;
  auto it = documents_.find(keyOf(label_path));
  return it == documents_.end() ? nullptr : it->second.document.lock();
}

Result<std::shared_ptr<AnnotationDocument>> AnnotationRegistry::adopt(
    std::shared_ptr<AnnotationDocument> document) {
  if (!document) return badInput("no document to share");
  if (document->labelPath().empty()) return document;
  if (auto held = find(document->labelPath())) {
    if (held->size() != document->size()) {
      return badInput(document->labelPath() + " is open with " + std::to_string(held->size()) +
                      " points, this scan has " + std::to_string(document->size()) +
                      ": not the same scan");
    }
    return held;
  }
  prune();
  const std::string key = keyOf(document->labelPath());
  documents_[key].document = document;
  // The observer holds the listeners weakly: a document may outlive the registry.
  std::weak_ptr<Listeners> listeners = listeners_;
  // Named by the label file it was shared for, even after a Save As moved its own path: the
  // windows follow the scan, not where its labels were last written.
  document->addObserver(
      [listeners, opened_as = document->labelPath()](const DocumentChange& change) {
        if (auto to = listeners.lock()) to->notify(opened_as, change);
      });
  return document;
}

Result<std::shared_ptr<AnnotationDocument>> AnnotationRegistry::acquire(
    const std::string& label_path, std::size_t point_count,
    const std::function<Result<AnnotationDocument>()>& make) {
  if (auto held = find(label_path)) {
    if (held->size() != point_count) {
      return badInput(label_path + " is open with " + std::to_string(held->size()) +
                      " points, this scan has " + std::to_string(point_count) +
                      ": not the same scan");
    }
    return held;
  }
  Result<AnnotationDocument> made = make();
  if (!made) return made.error();
  return adopt(std::make_shared<AnnotationDocument>(std::move(*made)));
}

std::size_t AnnotationRegistry::size() const {
  prune();
  return documents_.size();
}

int AnnotationRegistry::addListener(RegistryListener listener) {
  const int id = listeners_->next_id++;
  listeners_->list.emplace_back(id, std::move(listener));
  return id;
}

void AnnotationRegistry::removeListener(int id) {
  auto& list = listeners_->list;
  list.erase(
      std::remove_if(list.begin(), list.end(), [id](const auto& l) { return l.first == id; }),
      list.end());
}

}  // namespace lps

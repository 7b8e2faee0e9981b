#include "widgets/loading/ScanLoader.h"

#include <QFutureWatcher>
#include <QtConcurrent>

namespace lps {

ScanLoader::ScanLoader(std::size_t cache_capacity, QObject* parent)
    : QObject(parent), cache_(cache_capacity) {
  qRegisterMetaType<lps::ViewedScanPtr>("lps::ViewedScanPtr");
  // One worker: the machine's cores are better left to rendering, and loads finish in order.
  pool_.setMaxThreadCount(1);
}

ScanLoader::~ScanLoader() { pool_.waitForDone(); }

void ScanLoader::setEntries(std::vector<ScanEntry> entries) {
  entries_ = std::move(entries);
  cache_.clear();
  in_flight_.clear();
  wanted_ = -1;
  ++generation_;
}

bool ScanLoader::isCached(int index) const {
  return index >= 0 && index < size() && cache_.contains(key(index));
}

void ScanLoader::request(int index) {
  if (index < 0 || index >= size()) return;
  wanted_ = index;
  if (ViewedScanPtr scan = cache_.find(key(index))) {
    emit scanReady(index, scan);
    return;
  }
  emit loadingStarted(index);
  start(index);
}

void ScanLoader::prefetch(int index) {
  if (index < 0 || index >= size() || cache_.contains(key(index))) return;
  start(index);
}

void ScanLoader::replace(int index, ViewedScanPtr scan) {
  if (index >= 0 && index < size()) cache_.insert(key(index), std::move(scan));
}

ViewedScanPtr ScanLoader::cached(int index) {
  return index >= 0 && index < size() ? cache_.find(key(index)) : nullptr;
}

void ScanLoader::start(int index) {
  if (in_flight_.count(index)) return;  // its result will serve the request too
  in_flight_.insert(index);
  const ScanEntry entry = entries_[index];
  const uint64_t generation = generation_;
  auto* watcher = new QFutureWatcher<Outcome>(this);
  connect(watcher, &QFutureWatcher<Outcome>::finished, this, [=] {
    finish(index, generation, watcher->result());
    watcher->deleteLater();
  });
  watcher->setFuture(QtConcurrent::run(&pool_, [entry] {
    Result<ViewedScanPtr> loaded = loadViewedScan(entry);
    Outcome outcome;
    if (loaded) {
      outcome.scan = loaded.value();
    } else {
      outcome.error = QString::fromStdString(loaded.message());
    }
    return outcome;
  }));
}

void ScanLoader::finish(int index, uint64_t generation, const Outcome& outcome) {
  if (generation != generation_) return;  // the catalogue changed meanwhile
  in_flight_.erase(index);
  if (outcome.scan) cache_.insert(key(index), outcome.scan);
  if (index == wanted_) {
    if (outcome.scan) {
      emit scanReady(index, outcome.scan);
    } else {
      emit loadFailed(index, QString::fromStdString(entries_[index].scan_path), outcome.error);
    }
  }
  if (in_flight_.empty()) emit idle();
}

}  // namespace lps

#pragma once
// Decodes scans off the UI thread. A requested scan comes from the LRU cache at once when it is
// there; otherwise it is loaded on a worker thread and announced when done. Neighbours can be
// prefetched quietly into the cache. Failures carry the file and the reader's message.

#include <QMetaType>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <cstdint>
#include <set>
#include <vector>

#include "model/io/SemanticKittiDataset.h"
#include "model/viewing/ScanCache.h"
#include "model/viewing/ViewedScan.h"

namespace lps {

class ScanLoader : public QObject {
  Q_OBJECT
 public:
  explicit ScanLoader(std::size_t cache_capacity = 8, QObject* parent = nullptr);
  ~ScanLoader() override;

  // A new list of scans; the cache is cleared and loads still running are ignored.
  void setEntries(std::vector<ScanEntry> entries);
  int size() const { return static_cast<int>(entries_.size()); }

  // The scan the user wants to see: scanReady (or loadFailed) follows, synchronously when cached.
  void request(int index);
  void prefetch(int index);
  bool isCached(int index) const;
  bool isLoading() const { return !in_flight_.empty(); }
  int wanted() const { return wanted_; }
  // Puts a changed scan (e.g. with a prediction attached) in place of the cached one.
  void replace(int index, ViewedScanPtr scan);
  // The cached scan, null when it is not cached.
  ViewedScanPtr cached(int index);
  const ScanCache& cache() const { return cache_; }

 signals:
  void loadingStarted(int index);
  void scanReady(int index, lps::ViewedScanPtr scan);
  void loadFailed(int index, QString file, QString message);
  void idle();  // no load in flight any more

 private:
  struct Outcome {
    ViewedScanPtr scan;
    QString error;
  };
  void start(int index);
  void finish(int index, uint64_t generation, const Outcome& outcome);
  const std::string& key(int index) const { return entries_[index].scan_path; }

  std::vector<ScanEntry> entries_;
  ScanCache cache_;
  QThreadPool pool_;
  std::set<int> in_flight_;
  int wanted_ = -1;
  uint64_t generation_ = 0;
};

}  // namespace lps

Q_DECLARE_METATYPE(lps::ViewedScanPtr)

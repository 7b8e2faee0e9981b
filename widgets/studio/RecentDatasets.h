#pragma once
// The most recently opened datasets and scans, newest first, kept in QSettings.

#include <QSettings>
#include <QStringList>

namespace lps {

class RecentDatasets {
 public:
  explicit RecentDatasets(int capacity = 8) : capacity_(capacity) {}

  void load(const QSettings& settings);
  void save(QSettings& settings) const;
  // Moves (or adds) `path` to the front, dropping the oldest beyond capacity.
  void add(const QString& path);
  void remove(const QString& path) { paths_.removeAll(path); }
  const QStringList& paths() const { return paths_; }

 private:
  int capacity_;
  QStringList paths_;
};

}  // namespace lps

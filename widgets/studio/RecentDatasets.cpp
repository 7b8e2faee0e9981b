#include "widgets/studio/RecentDatasets.h"

namespace lps {

namespace {
const char* kKey = "recentDatasets";
}

void RecentDatasets::load(const QSettings& settings) {
  paths_ = settings.value(kKey).toStringList();
  while (paths_.size() > capacity_) paths_.removeLast();
}

void RecentDatasets::save(QSettings& settings) const { settings.setValue(kKey, paths_); }

void RecentDatasets::add(const QString& path) {
  paths_.removeAll(path);
  paths_.prepend(path);
  while (paths_.size() > capacity_) paths_.removeLast();
}

}  // namespace lps

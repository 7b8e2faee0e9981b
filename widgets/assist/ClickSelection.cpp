#include "widgets/assist/ClickSelection.h"

#include <QtConcurrent/QtConcurrentRun>

namespace lps {

ClickSelection::ClickSelection(QObject* parent) : QObject(parent) {
  watcher_ = new QFutureWatcher<Built>(this);
  connect(watcher_, &QFutureWatcherBase::finished, this, &ClickSelection::onBuilt);
}

void ClickSelection::prepare(ClickGraphKey key, std::function<PointGraph()> build) {
  if (key == wanted_key_ && (isReady() || (building_ && building_key_ == key))) return;
  wanted_key_ = std::move(key);
  wanted_build_ = std::move(build);
  if (isReady()) return;
  if (!building_) startBuild();  // else onBuilt starts the wanted one
}

void ClickSelection::startBuild() {
  building_ = true;
  building_key_ = wanted_key_;
  std::function<PointGraph()> build = wanted_build_;
  ClickGraphKey key = wanted_key_;
  watcher_->setFuture(QtConcurrent::run([build, key]() {
    return Built{key, std::make_shared<const PointGraph>(build())};
  }));
  emit preparing();
}

void ClickSelection::onBuilt() {
  building_ = false;
  Built built = watcher_->result();
  if (!(built.key == wanted_key_)) {
    if (wanted_build_) startBuild();  // what was wanted changed while it was built
    return;
  }
  graph_key_ = std::move(built.key);
  graph_ = std::move(built.graph);
  emit graphReady();
  if (!clicks_.empty()) solve();
}

void ClickSelection::add(Click click) {
  clicks_.push_back(click);
  if (isReady()) solve();
}

void ClickSelection::clear() {
  clicks_.clear();
  selection_.clear();
  emit selectionChanged();
}

int ClickSelection::positiveClicks() const {
  int n = 0;
  for (const Click& c : clicks_) n += c.positive;
  return n;
}

void ClickSelection::solve() {
  selection_.clear();
  const std::vector<uint8_t> chosen = segmentFromClicks(*graph_, clicks_);
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    if (chosen[i]) selection_.push_back(static_cast<uint32_t>(i));
  }
  emit selectionChanged();
}

}  // namespace lps

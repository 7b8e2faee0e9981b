#pragma once
// One click-to-segment session over a point set, for the window tools: the clicks, the point
// graph they act on (built on a worker thread, named by what it was built from) and the
// selection (model/assist/ClickSegmentation.h) they make. Clicks made while the graph is built
// wait, and are answered when it is ready.

#include <QFutureWatcher>
#include <QObject>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/assist/ClickSegmentation.h"
#include "model/assist/PointGraph.h"

namespace lps {

// What a graph is built from: a name for the point set (a scan file, a window of scans) and
// the region ids it used (empty when none beyond its own).
struct ClickGraphKey {
  std::string points;
  std::vector<uint32_t> classes;
  bool operator==(const ClickGraphKey& o) const {
    return points == o.points && classes == o.classes;
  }
};

class ClickSelection : public QObject {
  Q_OBJECT
 public:
  explicit ClickSelection(QObject* parent = nullptr);

  // The graph the clicks need from now on: kept when it is `key`'s, else built by `build` on a
  // worker thread (`build` must own what it reads). The clicks stay (same point indices).
  void prepare(ClickGraphKey key, std::function<PointGraph()> build);
  bool wants(const ClickGraphKey& key) const { return wanted_build_ && key == wanted_key_; }
  bool isReady() const { return graph_ && graph_key_ == wanted_key_; }
  bool isBuilding() const { return building_; }
  void add(Click click);
  void clear();  // the clicks and the selection
  const std::vector<Click>& clicks() const { return clicks_; }
  // The points the clicks select, ascending; empty while the graph is built.
  const std::vector<uint32_t>& selection() const { return selection_; }
  int positiveClicks() const;

 signals:
  void selectionChanged();  // after a click is answered, and after clear()
  void preparing();         // a build started
  void graphReady();

 private:
  struct Built {
    ClickGraphKey key;
    std::shared_ptr<const PointGraph> graph;
  };
  void startBuild();
  void onBuilt();
  void solve();

  std::vector<Click> clicks_;
  std::vector<uint32_t> selection_;
  ClickGraphKey wanted_key_;
  std::function<PointGraph()> wanted_build_;
  ClickGraphKey graph_key_;
  std::shared_ptr<const PointGraph> graph_;
  bool building_ = false;
  ClickGraphKey building_key_;
  QFutureWatcher<Built>* watcher_;
};

}  // namespace lps

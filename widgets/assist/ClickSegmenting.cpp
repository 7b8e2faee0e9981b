#include "widgets/assist/ClickSegmenting.h"

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>

#include "model/assist/ScanPointGraph.h"
#include "widgets/assist/ClusterPicking.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/studio/MainWindow.h"
#include "widgets/studio/StudioStatusBar.h"

namespace lps {

ClickSegmenting* ClickSegmenting::install(MainWindow* window, QMenu* menu) {
  if (ClickSegmenting* existing = of(window)) return existing;
  return new ClickSegmenting(window, menu);
}

ClickSegmenting* ClickSegmenting::of(MainWindow* window) {
  return window->findChild<ClickSegmenting*>("ClickSegmenting", Qt::FindDirectChildrenOnly);
}

ClickSegmenting::ClickSegmenting(MainWindow* window, QMenu* menu)
    : QObject(window), window_(window) {
  setObjectName("ClickSegmenting");
  tool_ = new QAction(tr("Clic&k-to-segment: click adds, Ctrl+click removes"), window);
  tool_->setShortcut(QKeySequence(tr("K")));
  tool_->setCheckable(true);
  commit_ = new QAction(tr("Click-to-segment: selection as a new instance"), window);
  commit_->setShortcuts({QKeySequence(Qt::Key_Return), QKeySequence(Qt::Key_Enter)});
  commit_to_active_ =
      new QAction(tr("Click-to-segment: add the selection to the active instance"), window);
  commit_to_active_->setShortcuts(
      {QKeySequence(Qt::SHIFT | Qt::Key_Return), QKeySequence(Qt::SHIFT | Qt::Key_Enter)});
  for (QAction* a : {tool_, commit_, commit_to_active_}) {
    window->addAction(a);
    menu->addAction(a);
  }
  // Enter belongs to the tool only while it is on.
  commit_->setEnabled(false);
  commit_to_active_->setEnabled(false);
  connect(tool_, &QAction::toggled, this, &ClickSegmenting::setActive);
  connect(commit_, &QAction::triggered, this, [this] { commit(false); });
  connect(commit_to_active_, &QAction::triggered, this, [this] { commit(true); });
  // Esc already clears the window's selection, which is where the tool shows its result.
  connect(window->clearSelectionAction(), &QAction::triggered, this, [this] {
    if (active_) discard();
  });
  connect(window, &MainWindow::scanShown, this, &ClickSegmenting::onScanShown);
  connect(window, &MainWindow::editToolChanged, this, [this](MainWindow::EditTool tool) {
    if (tool != MainWindow::EditTool::kNavigate) setActive(false);
  });
  if (ClusterPicking* clusters = ClusterPicking::of(window)) {
    connect(clusters->toolAction(), &QAction::toggled, this, [this](bool on) {
      if (on) setActive(false);
    });
  }
  // Connected after the window's own handlers, so the tool's selection replaces the pixel's.
  connect(window->rangeView(), &RangeImageView::pixelClicked, this, [this](int pixel) {
    const ViewedScanPtr& scan = window_->currentScan();
    if (!active_ || !scan || pixel < 0 || pixel >= scan->image.pixelCount()) return;
    onViewClick(scan->image.closestPoint(pixel));
  });
  connect(window->cloudView(), &PointCloudView::pointPicked, this, &ClickSegmenting::onViewClick);
  watcher_ = new QFutureWatcher<BuiltGraph>(this);
  connect(watcher_, &QFutureWatcherBase::finished, this, &ClickSegmenting::onGraphBuilt);
}

void ClickSegmenting::setActive(bool on) {
  if (tool_->isChecked() != on) tool_->setChecked(on);  // toggled() comes back here
  if (on == active_) return;
  active_ = on;
  commit_->setEnabled(on);
  commit_to_active_->setEnabled(on);
  discard();
  if (on) {
    ClusterPicking* clusters = ClusterPicking::of(window_);
    if (clusters && clusters->isActive()) clusters->setActive(false);
    // Clicks must reach the tool, not a brush or lasso.
    window_->setEditTool(MainWindow::EditTool::kNavigate);
    ensureGraph();
  } else if (window_->editTool() == MainWindow::EditTool::kNavigate) {
    window_->setEditTool(MainWindow::EditTool::kNavigate);  // the status bar's tool text
  }
  showStatus();
}

bool ClickSegmenting::currentKey(GraphKey& key) const {
  const ViewedScanPtr& scan = window_->currentScan();
  if (!scan) return false;
  key.scan_path = scan->entry.scan_path;
  key.classes.clear();
  if (scan->hasPrediction()) {
    const LabelSchema& schema = window_->schema();
    key.classes.resize(scan->pointCount());
    for (std::size_t i = 0; i < key.classes.size(); ++i) {
      key.classes[i] = static_cast<uint32_t>(schema.toLearning(scan->prediction->semantic(i)) + 1);
    }
  }
  return true;
}

bool ClickSegmenting::isReady() {
  GraphKey key;
  return graph_.graph && currentKey(key) && key == graph_.key;
}

void ClickSegmenting::ensureGraph() {
  GraphKey key;
  if (!currentKey(key) || (graph_.graph && key == graph_.key)) return;
  if (building_ && key == building_key_) return;
  building_ = true;
  building_key_ = key;
  const ViewedScanPtr scan = window_->currentScan();
  watcher_->setFuture(QtConcurrent::run([scan, key]() {
    return BuiltGraph{key,
                      std::make_shared<const PointGraph>(scanPointGraph(scan->scan, key.classes))};
  }));
  showStatus();
}

void ClickSegmenting::onGraphBuilt() {
  building_ = false;
  BuiltGraph built = watcher_->result();
  GraphKey key;
  if (currentKey(key) && key == built.key) {
    graph_ = std::move(built);
    emit graphReady();
    if (!clicks_.empty()) updateSelection();
  } else if (active_) {
    ensureGraph();  // the scan changed while it was built
  }
  showStatus();
}

void ClickSegmenting::onScanShown() {
  discard();
  if (active_) ensureGraph();
  showStatus();
}

void ClickSegmenting::onViewClick(int32_t point) {
  if (!active_ || point < 0) return;
  click(point, !(QApplication::keyboardModifiers() & Qt::ControlModifier));
}

void ClickSegmenting::click(int32_t point, bool positive) {
  const ViewedScanPtr& scan = window_->currentScan();
  if (!scan || point < 0 || static_cast<std::size_t>(point) >= scan->pointCount()) return;
  clicks_.push_back(Click{static_cast<uint32_t>(point), positive});
  if (isReady()) {
    updateSelection();
  } else {
    ensureGraph();
    showStatus();
  }
}

void ClickSegmenting::updateSelection() {
  selection_.clear();
  if (!clicks_.empty() && isReady()) {
    const std::vector<uint8_t> chosen = segmentFromClicks(*graph_.graph, clicks_);
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      if (chosen[i]) selection_.push_back(static_cast<uint32_t>(i));
    }
  }
  // The last click's point first: the range image keeps it in view.
  std::vector<int32_t> shown(selection_.begin(), selection_.end());
  if (!clicks_.empty()) {
    auto last = std::lower_bound(shown.begin(), shown.end(), int32_t(clicks_.back().point));
    if (last != shown.end() && *last == int32_t(clicks_.back().point)) {
      std::rotate(shown.begin(), last, last + 1);
    }
  }
  window_->selection()->selectPoints(std::move(shown));
  showStatus();
  emit selectionUpdated();
}

bool ClickSegmenting::commit(bool add_to_active) {
  AnnotationController* editing = window_->editing();
  StudioStatusBar* status = window_->studioStatusBar();
  if (!active_ || !editing->document()) return false;
  if (!clicks_.empty() && !isReady()) {
    status->setWarning(tr("click-to-segment is still preparing the scan: press Enter again then"));
    return false;
  }
  if (selection_.empty()) {
    status->setWarning(tr("nothing selected: click an object first"));
    return false;
  }
  if (add_to_active && !editing->activeInstance()) {
    status->setWarning(tr("no active instance to add the selection to"));
    return false;
  }
  const uint64_t before = editing->document()->revision();
  editing->applyToPoints(add_to_active ? StrokeMode::kExtendInstance : StrokeMode::kNewInstance,
                         selection_);
  if (editing->document()->revision() == before) return false;
  discard();
  return true;
}

void ClickSegmenting::discard() {
  const bool had = !clicks_.empty() || !selection_.empty();
  clicks_.clear();
  selection_.clear();
  if (had) {
    window_->selection()->clearSelection();
    emit selectionUpdated();
  }
  showStatus();
}

void ClickSegmenting::showStatus() {
  if (!active_) return;
  StudioStatusBar* status = window_->studioStatusBar();
  int positive = 0;
  for (const Click& c : clicks_) positive += c.positive;
  const QString counts = tr("%1 positive, %2 negative clicks")
                             .arg(positive)
                             .arg(static_cast<int>(clicks_.size()) - positive);
  if (building_) {
    status->setToolInfo(tr("tool: click-to-segment, preparing the scan (%1 wait)").arg(counts));
  } else {
    status->setToolInfo(tr("tool: click-to-segment, %1, %2 points (Enter: new instance, "
                           "Shift+Enter: add to active, Ctrl+click: remove, Esc: discard)")
                            .arg(counts)
                            .arg(selection_.size()));
  }
}

}  // namespace lps

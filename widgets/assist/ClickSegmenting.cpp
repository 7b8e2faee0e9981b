#include "widgets/assist/ClickSegmenting.h"

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <algorithm>

#include "model/assist/ScanPointGraph.h"
#include "model/schema/LabelSchema.h"
#include "widgets/assist/ClusterPicking.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/editing/EditTool.h"
#include "widgets/editing/EditingSession.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/window/StudioHost.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {

ClickSegmenting* ClickSegmenting::install(StudioHost* window, QMenu* menu) {
  if (ClickSegmenting* existing = of(window)) return existing;
  return new ClickSegmenting(window, menu);
}

ClickSegmenting* ClickSegmenting::of(StudioHost* window) {
  return window->findChild<ClickSegmenting*>("ClickSegmenting", Qt::FindDirectChildrenOnly);
}

ClickSegmenting::ClickSegmenting(StudioHost* window, QMenu* menu)
    : QObject(window), window_(window), session_(new ClickSelection(this)) {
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
  connect(window, &StudioHost::scanShown, this, [this] {
    discard();
    if (active_) prepare();
  });
  connect(window->session(), &EditingSession::editToolChanged, this, [this](EditTool tool) {
    if (tool != EditTool::kNavigate) setActive(false);
  });
  if (ClusterPicking* clusters = ClusterPicking::of(window)) {
    connect(clusters->toolAction(), &QAction::toggled, this, [this](bool on) {
      if (on) setActive(false);
    });
  }
  connect(window->rangeView(), &RangeImageView::pixelClicked, this, [this](int pixel) {
    const ViewedScanPtr& scan = window_->currentScan();
    if (!active_ || !scan || pixel < 0 || pixel >= scan->image.pixelCount()) return;
    onViewClick(scan->image.closestPoint(pixel));
  });
  connect(window->cloudView(), &PointCloudView::pointPicked, this, &ClickSegmenting::onViewClick);
  // Queued: the window's own click handler (selecting the clicked pixel or point) runs first,
  // whichever was connected first, and the tool's selection replaces it.
  connect(session_, &ClickSelection::selectionChanged, this, &ClickSegmenting::showSelection,
          Qt::QueuedConnection);
  connect(session_, &ClickSelection::preparing, this, &ClickSegmenting::showStatus);
  connect(session_, &ClickSelection::graphReady, this, &ClickSegmenting::showStatus);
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
    window_->session()->setEditTool(EditTool::kNavigate);
    prepare();
  } else if (window_->session()->editTool() == EditTool::kNavigate) {
    window_->session()->setEditTool(EditTool::kNavigate);  // the status bar's tool text
  }
  showStatus();
}

void ClickSegmenting::prepare() {
  const ViewedScanPtr scan = window_->currentScan();
  if (!scan || prepared_for_.lock() == scan) return;
  prepared_for_ = scan;
  ClickGraphKey key{scan->entry.scan_path, {}};
  if (scan->hasPrediction()) {
    const LabelSchema& schema = window_->schema();
    key.classes.resize(scan->pointCount());
    for (std::size_t i = 0; i < key.classes.size(); ++i) {
      key.classes[i] = static_cast<uint32_t>(schema.toLearning(scan->prediction->semantic(i)) + 1);
    }
  }
  if (session_->wants(key)) return;
  std::vector<uint32_t> classes = key.classes;
  session_->prepare(std::move(key), [scan, classes = std::move(classes)] {
    return scanPointGraph(scan->scan, classes);
  });
}

void ClickSegmenting::onViewClick(int32_t point) {
  if (!active_ || point < 0) return;
  click(point, !(QApplication::keyboardModifiers() & Qt::ControlModifier));
}

void ClickSegmenting::click(int32_t point, bool positive) {
  const ViewedScanPtr& scan = window_->currentScan();
  if (!scan || point < 0 || static_cast<std::size_t>(point) >= scan->pointCount()) return;
  prepare();  // a prediction attached since (a new scan object) asks for another graph
  session_->add(Click{static_cast<uint32_t>(point), positive});
  showStatus();
}

void ClickSegmenting::showSelection() {
  if (!active_ || clicks().empty()) return showStatus();  // discard() clears the selection
  // The last click's point first: the range image keeps it in view.
  const std::vector<uint32_t>& selected = session_->selection();
  std::vector<int32_t> shown(selected.begin(), selected.end());
  if (!clicks().empty()) {
    const auto last_point = static_cast<int32_t>(clicks().back().point);
    auto last = std::lower_bound(shown.begin(), shown.end(), last_point);
    if (last != shown.end() && *last == last_point) std::rotate(shown.begin(), last, last + 1);
  }
  window_->selection()->selectPoints(std::move(shown));
  showStatus();
}

bool ClickSegmenting::commit(bool add_to_active) {
  AnnotationController* editing = window_->editing();
  StudioStatusBar* status = window_->studioStatusBar();
  if (!active_ || !editing->document()) return false;
  if (!clicks().empty() && !isReady()) {
    status->setWarning(tr("click-to-segment is still preparing the scan: press Enter again then"));
    return false;
  }
  if (selection().empty()) {
    status->setWarning(tr("nothing selected: click an object first"));
    return false;
  }
  if (add_to_active && !editing->activeInstance()) {
    status->setWarning(tr("no active instance to add the selection to"));
    return false;
  }
  const uint64_t before = editing->document()->revision();
  editing->applyToPoints(add_to_active ? StrokeMode::kExtendInstance : StrokeMode::kNewInstance,
                         selection());
  if (editing->document()->revision() == before) return false;
  discard();
  return true;
}

void ClickSegmenting::discard() {
  const bool had = !clicks().empty() || !selection().empty();
  session_->clear();
  if (had) window_->selection()->clearSelection();
  showStatus();
}

void ClickSegmenting::showStatus() {
  if (!active_) return;
  const int positive = session_->positiveClicks();
  const QString counts = tr("%1 positive, %2 negative clicks")
                             .arg(positive)
                             .arg(static_cast<int>(clicks().size()) - positive);
  window_->studioStatusBar()->setToolInfo(
      session_->isBuilding() && !isReady()
          ? tr("tool: click-to-segment, preparing the scan (%1 wait)").arg(counts)
          : tr("tool: click-to-segment, %1, %2 points (Enter: new instance, Shift+Enter: add to "
               "active, Ctrl+click: remove, Esc: discard)")
                .arg(counts)
                .arg(selection().size()));
}

}  // namespace lps

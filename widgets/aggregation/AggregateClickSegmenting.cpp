#include "widgets/aggregation/AggregateClickSegmenting.h"

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QToolBar>

#include "model/assist/DrawnPointsGraph.h"
#include "widgets/aggregation/AggregateWindow.h"
#include "widgets/assist/ClickSelection.h"

namespace lps {

AggregateClickSegmenting* AggregateClickSegmenting::install(AggregateWindow* window) {
  if (AggregateClickSegmenting* existing = of(window)) return existing;
  return new AggregateClickSegmenting(window);
}

AggregateClickSegmenting* AggregateClickSegmenting::of(AggregateWindow* window) {
  return window->findChild<AggregateClickSegmenting*>("AggregateClickSegmenting",
                                                      Qt::FindDirectChildrenOnly);
}

AggregateClickSegmenting::AggregateClickSegmenting(AggregateWindow* window)
    : QObject(window), window_(window), session_(new ClickSelection(this)) {
  setObjectName("AggregateClickSegmenting");
  tool_ = new QAction(tr("Click-to-segment"), window);
  tool_->setObjectName("aggregate-click-segment");
  tool_->setShortcut(QKeySequence(tr("K")));
  tool_->setToolTip(
      tr("Click adds the object there, Ctrl+click removes; Enter: a new instance "
         "of the chosen class; Esc: discard (K)"));
  tool_->setCheckable(true);
  commit_ = new QAction(tr("Click-to-segment: selection as a new instance"), window);
  commit_->setShortcuts({QKeySequence(Qt::Key_Return), QKeySequence(Qt::Key_Enter)});
  discard_ = new QAction(tr("Click-to-segment: discard the clicks"), window);
  discard_->setShortcut(QKeySequence(Qt::Key_Escape));
  for (QAction* a : {tool_, commit_, discard_}) {
    a->setShortcutContext(Qt::WindowShortcut);
    window->addAction(a);
  }
  commit_->setEnabled(false);
  discard_->setEnabled(false);
  if (QToolBar* bar = window->findChild<QToolBar*>("aggregate-tools")) bar->addAction(tool_);
  connect(tool_, &QAction::toggled, this, &AggregateClickSegmenting::setActive);
  connect(commit_, &QAction::triggered, this, &AggregateClickSegmenting::commit);
  connect(discard_, &QAction::triggered, this, &AggregateClickSegmenting::discard);
  connect(window, &AggregateWindow::loaded, this, [this](bool ok) {
    session_->clear();
    if (ok && active_) prepare();
  });
  connect(window, &AggregateWindow::toolChanged, this, [this](CloudTool tool) {
    if (tool != CloudTool::kNone) setActive(false);
  });
  connect(window->view(), &PointCloudView::pointPicked, this, [this](int point) {
    if (active_ && point >= 0) {
      click(static_cast<uint32_t>(point),
            !(QApplication::keyboardModifiers() & Qt::ControlModifier));
    }
  });
  // Queued: the window's own click handler (its status text) runs first.
  connect(session_, &ClickSelection::selectionChanged, this,
          &AggregateClickSegmenting::showSelection, Qt::QueuedConnection);
  connect(session_, &ClickSelection::preparing, this, &AggregateClickSegmenting::showSelection);
}

void AggregateClickSegmenting::setActive(bool on) {
  if (tool_->isChecked() != on) tool_->setChecked(on);  // toggled() comes back here
  if (on == active_) return;
  active_ = on;
  commit_->setEnabled(on);
  discard_->setEnabled(on);
  // Esc is the tool's while it is on, the window's Close otherwise.
  QAction* close = window_->closeAction();
  close->setShortcuts(on ? QList<QKeySequence>{QKeySequence::Close}
                         : QList<QKeySequence>{QKeySequence::Close, QKeySequence(Qt::Key_Escape)});
  session_->clear();
  if (on) {
    window_->setTool(CloudTool::kNone);  // clicks must reach the tool
    prepare();
  }
}

void AggregateClickSegmenting::prepare() {
  const SequenceAggregate* aggregate = window_->aggregate();
  if (!aggregate || !window_->hasAggregate()) return;
  const RegisteredWindow& w = aggregate->window();
  ClickGraphKey key{"aggregate " + w.sequence + " " + std::to_string(w.first) + "-" +
                        std::to_string(w.last) + " " + std::to_string(aggregate->size()),
                    {}};
  if (session_->wants(key)) return;
  session_->prepare(std::move(key), drawnPointsGraphBuilder(*aggregate, window_->displaySubset()));
}

bool AggregateClickSegmenting::isReady() const { return session_->isReady(); }

void AggregateClickSegmenting::click(uint32_t display_point, bool positive) {
  if (!window_->hasAggregate() || display_point >= window_->displaySubset().voxelCount()) return;
  prepare();
  session_->add(Click{display_point, positive});
  QMetaObject::invokeMethod(this, &AggregateClickSegmenting::showSelection, Qt::QueuedConnection);
}

bool AggregateClickSegmenting::commit() {
  if (!active_ || session_->selection().empty()) {
    window_->statusLabel()->setText(session_->clicks().empty() || session_->isReady()
                                        ? tr("Nothing selected: click an object first")
                                        : tr("Click-to-segment is still preparing the scans"));
    return false;
  }
  const Status done =
      window_->applyToDisplayPoints(session_->selection(), StrokeMode::kNewInstance);
  if (!done) {
    window_->statusLabel()->setText(QString::fromStdString(done.message()));
    return false;
  }
  session_->clear();
  return true;
}

void AggregateClickSegmenting::discard() { session_->clear(); }

void AggregateClickSegmenting::showSelection() {
  const std::vector<uint32_t>& s = session_->selection();
  window_->view()->setSelectedPoints(std::vector<int32_t>(s.begin(), s.end()));
  window_->view()->requestRender();
  if (!active_) return;
  const int positive = session_->positiveClicks();
  const int negative = static_cast<int>(session_->clicks().size()) - positive;
  window_->statusLabel()->setText(
      session_->isBuilding()
          ? tr("Click-to-segment: preparing the drawn points (%1 clicks wait)")
                .arg(session_->clicks().size())
          : tr("Click-to-segment: %1 positive, %2 negative clicks, %3 drawn points (Enter: new "
               "instance, Ctrl+click: remove, Esc: discard)")
                .arg(positive)
                .arg(negative)
                .arg(s.size()));
}

}  // namespace lps

#include "widgets/workflow/ProjectReview.h"

#include <QAction>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QTimer>
#include <QToolBar>
#include <map>

#include "widgets/editing/AnnotationController.h"
#include "widgets/navigator/ScanNavigatorDock.h"
#include "widgets/review/ReviewMenu.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/studio/MainWindow.h"
#include "widgets/studio/StudioStatusBar.h"

namespace lps {

ProjectReview::ProjectReview(MainWindow* window)
    : QObject(window), window_(window), me_(currentIdentity()), heartbeat_(new QTimer(this)) {
  setObjectName("ProjectReview");
  heartbeat_->setInterval(static_cast<int>(kDefaultHeartbeatMs));
  connect(heartbeat_, &QTimer::timeout, this, &ProjectReview::heartbeat);
  connect(window_, &MainWindow::scanShown, this, &ProjectReview::onScanShown);
}

ProjectReview::~ProjectReview() { leaveScan(); }

ProjectReview* ProjectReview::install(MainWindow* window) {
  auto* review = new ProjectReview(window);
  review->banner_ = new QToolBar(tr("Read-only"), window);
  review->banner_->setObjectName("ReadOnlyBanner");
  review->banner_->setMovable(false);
  review->banner_label_ = new QLabel(review->banner_);
  review->banner_label_->setStyleSheet("QLabel { background: #f6d155; padding: 4px; }");
  review->banner_->addWidget(review->banner_label_);
  window->addToolBarBreak(Qt::TopToolBarArea);
  window->addToolBar(Qt::TopToolBarArea, review->banner_);
  review->banner_->hide();

  QMenu* menu = reviewMenu(window);
  menu->addSeparator();
  QAction* approve = menu->addAction(tr("&Approve scan..."));
  connect(approve, &QAction::triggered, review, [review, window] {
    bool ok = false;
    const QString text = QInputDialog::getMultiLineText(window, tr("Approve scan"),
                                                        tr("Comment (optional):"), {}, &ok);
    if (ok) review->approveCurrent(text);
  });
  QAction* reject = menu->addAction(tr("&Reject scan..."));
  connect(reject, &QAction::triggered, review, [review, window] {
    bool ok = false;
    const QString text = QInputDialog::getMultiLineText(
        window, tr("Reject scan"), tr("What is wrong (the selected points are kept with it):"), {},
        &ok);
    if (ok) review->rejectCurrent(text);
  });
  QAction* next_todo = menu->addAction(tr("Next scan to &do"));
  next_todo->setShortcut(QKeySequence(QObject::tr("Ctrl+Alt+D")));
  connect(next_todo, &QAction::triggered, review,
          [review] { review->showNext(ReviewWork::kToDo); });
  QAction* next_review = menu->addAction(tr("Next scan to re&view"));
  next_review->setShortcut(QKeySequence(QObject::tr("Ctrl+Alt+R")));
  connect(next_review, &QAction::triggered, review,
          [review] { review->showNext(ReviewWork::kToReview); });
  return review;
}

ProjectReview* ProjectReview::of(MainWindow* window) {
  return window->findChild<ProjectReview*>("ProjectReview");
}

void ProjectReview::setUser(const std::string& user) { me_ = currentIdentity(user); }

QString ProjectReview::bannerText() const {
  return banner_label_ && banner_ && !banner_->isHidden() ? banner_label_->text() : QString();
}

std::string ProjectReview::scanName(int index) const {
  const ScanCatalogue* catalogue = window_->catalogue();
  if (!catalogue || index < 0 || static_cast<std::size_t>(index) >= catalogue->size()) return {};
  return catalogue->displayName(static_cast<std::size_t>(index));
}

void ProjectReview::reportError(const QString& message) {
  last_error_ = message;
  window_->studioStatusBar()->setWarning(tr("project database: %1").arg(message));
}

bool ProjectReview::ensureDatabase(bool create) {
  const ScanCatalogue* catalogue = window_->catalogue();
  if (!catalogue || !catalogue->isDataset()) return false;
  if (db_for_ == catalogue->path() && (db_ || !create)) return db_.has_value();
  leaveScan();
  db_.reset();
  db_for_ = catalogue->path();
  // Only a dataset that has a database gets one on opening: viewing never writes beside the
  // data; the first review action creates it.
  const std::string path = ProjectDatabase::defaultPath(catalogue->path());
  if (!create && !QFileInfo::exists(QString::fromStdString(path))) return false;
  auto db = ProjectDatabase::open(path);
  if (!db) {
    reportError(QString::fromStdString(db.message()) + tr(" (review state and locks are off)"));
    return false;
  }
  db_.emplace(std::move(*db));
  return true;
}

void ProjectReview::leaveScan() {
  heartbeat_->stop();
  // Uses the remembered name: this also runs while the window is being destroyed.
  if (db_ && shown_ >= 0 && holds_lock_) {
    const std::string& scan = shown_scan_;
    const double seconds = shown_since_.isValid() ? shown_since_.elapsed() / 1000.0 : 0.0;
    if (seconds > 0.0) db_->addTimeSpent(scan, me_.user, seconds);
    releaseScanLock(*db_, scan, me_);
  }
  holds_lock_ = false;
  shown_ = -1;
}

void ProjectReview::lockScan(int index) {
  read_only_reason_.clear();
  shown_scan_ = scanName(index);
  const std::string& scan = shown_scan_;
  auto attempt = acquireScanLock(*db_, scan, me_, stale_after_ms_);
  if (!attempt) {
    reportError(QString::fromStdString(attempt.message()));
  } else if (!attempt->acquired) {
    read_only_reason_ = tr("Read-only: %1 is being edited by %2. Your changes cannot be saved "
                           "here until the lock is released.")
                            .arg(QString::fromStdString(scan),
                                 QString::fromStdString(describeLockOwner(attempt->holder->owner)));
  } else {
    holds_lock_ = true;
    shown_since_.start();
    heartbeat_->start();
    if (attempt->taken_over) {
      window_->studioStatusBar()->setWarning(
          tr("took over the stale lock of %1 from %2")
              .arg(QString::fromStdString(scan),
                   QString::fromStdString(describeLockOwner(attempt->taken_over->owner))));
    }
  }
  window_->setSaveBlocked(read_only_reason_);
  if (banner_) {
    banner_label_->setText(read_only_reason_);
    banner_->setVisible(!read_only_reason_.isEmpty());
  }
}

void ProjectReview::heartbeat() {
  if (!db_ || shown_ < 0 || !holds_lock_) return;
  if (auto s = heartbeatScanLock(*db_, shown_scan_, me_); !s) {
    holds_lock_ = false;
    heartbeat_->stop();
    read_only_reason_ = QString::fromStdString(s.message());
    window_->setSaveBlocked(read_only_reason_);
    if (banner_) {
      banner_label_->setText(read_only_reason_);
      banner_->show();
    }
  }
}

void ProjectReview::onScanShown(int index) {
  if (!ensureDatabase(false)) {
    window_->setSaveBlocked({});
    return;
  }
  if (index != shown_) {
    leaveScan();
    shown_ = index;
    lockScan(index);
    showRejection(index);
  }
  refreshColumns();
}

void ProjectReview::refreshColumns() {
  const ScanCatalogue* catalogue = window_->catalogue();
  if (!db_ || !catalogue) return;
  auto rows = db_->reviews();
  if (!rows) {
    reportError(QString::fromStdString(rows.message()));
    return;
  }
  std::map<std::string, const ScanReview*> by_scan;
  for (const auto& r : *rows) by_scan[r.scan] = &r;
  std::map<std::string, std::pair<int, int>> progress;  // approved, total per sequence
  ScanNavigatorDock* navigator = window_->navigator();
  for (std::size_t i = 0; i < catalogue->size(); ++i) {
    const auto it = by_scan.find(catalogue->displayName(i));
    const ReviewState state = it == by_scan.end() ? ReviewState::kToDo : it->second->state;
    const QString assignee = it == by_scan.end() || !it->second->assignee
                                 ? QString()
                                 : QString::fromStdString(*it->second->assignee);
    navigator->setReview(i, reviewStateLabel(state), assignee);
    auto& [approved, total] = progress[catalogue->entry(i).sequence];
    approved += state == ReviewState::kApproved;
    ++total;
  }
  for (const auto& [sequence, counts] : progress) {
    navigator->setSequenceProgress(sequence, counts.first, counts.second);
  }
  emit reviewChanged();
}

void ProjectReview::showRejection(int index) {
  auto review = db_->review(scanName(index));
  if (!review || review->state != ReviewState::kRejected) return;
  auto comments = db_->comments(scanName(index));
  if (!comments || comments->empty()) return;
  const ScanComment& last = comments->back();
  window_->studioStatusBar()->setWarning(
      tr("rejected by %1: %2")
          .arg(QString::fromStdString(last.author), QString::fromStdString(last.text)));
  // The rejection's points, once the document of this scan is there.
  for (auto it = comments->rbegin(); it != comments->rend(); ++it) {
    if (it->points.empty()) continue;
    window_->selection()->selectPoints(std::vector<int32_t>(it->points.begin(), it->points.end()));
    break;
  }
}

bool ProjectReview::setVerdict(ReviewState state, const QString& comment) {
  const int shown = window_->currentIndex();
  if (!ensureDatabase(true) || shown < 0) return false;
  if (shown_ != shown) onScanShown(shown);  // a database made just now: lock the scan first
  const std::string scan = scanName(shown_);
  // A rejection keeps the current selection with its comment, in the same transaction.
  std::vector<uint32_t> points;
  if (state == ReviewState::kRejected) {
    for (int32_t p : window_->selection()->selectedPoints()) {
      if (p >= 0) points.push_back(static_cast<uint32_t>(p));
    }
  }
  const Status s =
      db_->setState(scan, state, me_.user, ProjectRole::kReviewer, comment.toStdString(), points);
  if (!s) {
    reportError(QString::fromStdString(s.message()));
    return false;
  }
  window_->studioStatusBar()->showMessage(
      tr("%1 %2").arg(QString::fromStdString(scan), reviewStateLabel(state)), 5000);
  refreshColumns();
  return true;
}

bool ProjectReview::approveCurrent(const QString& comment) {
  return setVerdict(ReviewState::kApproved, comment);
}

bool ProjectReview::rejectCurrent(const QString& comment) {
  return setVerdict(ReviewState::kRejected, comment);
}

bool ProjectReview::showNext(ReviewWork work) {
  const ScanCatalogue* catalogue = window_->catalogue();
  if (!ensureDatabase(true) || !catalogue) return false;
  std::vector<ReviewState> states(catalogue->size(), ReviewState::kToDo);
  for (std::size_t i = 0; i < catalogue->size(); ++i) {
    auto r = db_->review(catalogue->displayName(i));
    if (!r) {
      reportError(QString::fromStdString(r.message()));
      return false;
    }
    states[i] = r->state;
  }
  const std::size_t current = shown_ >= 0 ? static_cast<std::size_t>(shown_) : states.size();
  const auto next = nextScanNeeding(states, current, work);
  if (!next) {
    window_->studioStatusBar()->showMessage(
        work == ReviewWork::kToDo ? tr("no scan left to do") : tr("no scan waiting for review"),
        5000);
    return false;
  }
  window_->showScan(static_cast<int>(*next));
  return true;
}

}  // namespace lps

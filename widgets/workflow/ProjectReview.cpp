#include "widgets/workflow/ProjectReview.h"

#include <QAction>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QTimer>
#include <QToolBar>
#include <map>

#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/editing/EditingSession.h"
#include "widgets/navigator/ScanNavigatorDock.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/window/StudioHost.h"
#include "widgets/window/StudioStatusBar.h"
#include "widgets/workflow/ScanCommentsDock.h"

namespace lps {

ProjectReview::ProjectReview(StudioHost* window)
    : QObject(window), window_(window), me_(currentIdentity()), heartbeat_(new QTimer(this)) {
  setObjectName("ProjectReview");
  heartbeat_->setInterval(static_cast<int>(kDefaultHeartbeatMs));
  connect(heartbeat_, &QTimer::timeout, this, &ProjectReview::heartbeat);
  connect(window_, &StudioHost::scanOpening, this, &ProjectReview::onScanOpening);
  connect(window_, &StudioHost::scanShown, this, &ProjectReview::onScanShown);
}

ProjectReview::~ProjectReview() { leaveScan(); }

ProjectReview* ProjectReview::install(StudioHost* window, QMenu* menu) {
  auto* review = new ProjectReview(window);
  review->banner_ = new QToolBar(tr("Read-only"), window);
  review->banner_->setObjectName("ReadOnlyBanner");
  review->banner_->setMovable(false);
  review->banner_label_ = new QLabel(review->banner_);
  review->banner_label_->setStyleSheet("QLabel { background: #f6d155; padding: 4px; }");
  review->banner_->addWidget(review->banner_label_);
  review->retry_ = review->banner_->addAction(tr("Try again"));
  review->retry_->setObjectName("RetryLockAction");
  review->retry_->setToolTip(tr("Ask again for the lock of this scan"));
  connect(review->retry_, &QAction::triggered, review, &ProjectReview::retryLock);
  window->addToolBarBreak(Qt::TopToolBarArea);
  window->addToolBar(Qt::TopToolBarArea, review->banner_);
  review->banner_->hide();

  review->comments_dock_ = new ScanCommentsDock(window);
  window->addDockWidget(Qt::RightDockWidgetArea, review->comments_dock_);
  review->comments_dock_->hide();
  connect(review->comments_dock_, &ScanCommentsDock::commentActivated, review,
          &ProjectReview::restoreComment);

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
  QAction* comment = menu->addAction(tr("&Comment on scan..."));
  comment->setShortcut(QKeySequence(QObject::tr("Ctrl+Alt+M")));
  connect(comment, &QAction::triggered, review, [review, window] {
    bool ok = false;
    const QString text = QInputDialog::getMultiLineText(
        window, tr("Comment on scan"), tr("Comment (the selected points and the view are kept):"),
        {}, &ok);
    if (ok) review->commentCurrent(text);
  });
  QMenu* mark = menu->addMenu(tr("&Mark scan as"));
  for (ReviewState state : {ReviewState::kToDo, ReviewState::kInProgress, ReviewState::kLabelled,
                            ReviewState::kInReview}) {
    QAction* action = mark->addAction(reviewStateLabel(state));
    connect(action, &QAction::triggered, review, [review, state] { review->markCurrent(state); });
  }
  QAction* name = menu->addAction(tr("Your &name..."));
  name->setObjectName("ReviewUserNameAction");
  connect(name, &QAction::triggered, review, [review, window] {
    bool ok = false;
    const QString text =
        QInputDialog::getText(window, tr("Your name"),
                              tr("Name on locks, states and comments (default: the login name):"),
                              QLineEdit::Normal, review->userName(), &ok);
    if (ok && !text.trimmed().isEmpty()) review->setUser(text.trimmed().toStdString());
  });
  menu->addAction(review->comments_dock_->toggleViewAction());
  QAction* next_todo = menu->addAction(tr("Next scan to &do"));
  next_todo->setShortcut(QKeySequence(QObject::tr("Ctrl+Alt+D")));
  connect(next_todo, &QAction::triggered, review,
          [review] { review->showNext(ReviewWork::kToDo); });
  QAction* next_review = menu->addAction(tr("Next scan to re&view"));
  next_review->setShortcut(QKeySequence(QObject::tr("Ctrl+Alt+R")));
  connect(next_review, &QAction::triggered, review,
          [review] { review->showNext(ReviewWork::kToReview); });

  // The navigator's context menu acts on its selected scans.
  ScanNavigatorDock* navigator = window->navigator();
  auto* assign = new QAction(tr("Assign selected scans to..."), navigator);
  assign->setObjectName("AssignScansAction");
  connect(assign, &QAction::triggered, review, [review, window, navigator] {
    bool ok = false;
    const QString name = QInputDialog::getText(
        window, tr("Assign scans"), tr("Annotator (empty: nobody):"), QLineEdit::Normal, {}, &ok);
    if (ok) review->assignScans(navigator->selectedScans(), name.trimmed());
  });
  auto* reviewer = new QAction(tr("Set reviewer of selected scans..."), navigator);
  reviewer->setObjectName("SetReviewerAction");
  connect(reviewer, &QAction::triggered, review, [review, window, navigator] {
    bool ok = false;
    const QString name = QInputDialog::getText(
        window, tr("Set reviewer"), tr("Reviewer (empty: anyone):"), QLineEdit::Normal, {}, &ok);
    if (ok) review->setReviewerOf(navigator->selectedScans(), name.trimmed());
  });
  navigator->addScanAction(assign);
  navigator->addScanAction(reviewer);
  return review;
}

ProjectReview* ProjectReview::of(StudioHost* window) {
  return window->findChild<ProjectReview*>("ProjectReview");
}

void ProjectReview::setUser(const std::string& user) {
  leaveScan();  // released under the old name, taken again under the new one
  me_ = currentIdentity(user);
  if (!db_) return;
  // Other windows keep the locks they hold under the old name until they close.
  locks_ = std::make_shared<HeldScanLocks>(db_, me_, stale_after_ms_);
  const int index = window_->currentIndex();
  if (index < 0) return;
  shown_ = index;
  lockScan(index);
}

void ProjectReview::setStaleAfterMs(int64_t ms) {
  stale_after_ms_ = ms;
  if (locks_) locks_->setStaleAfterMs(ms);
}

std::shared_ptr<HeldScanLocks> ProjectReview::scanLocks() {
  ensureDatabase(false);
  return locks_;
}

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
  if (db_for_ == catalogue->path() && (db_ || !create)) return db_ != nullptr;
  leaveScan();
  db_.reset();
  locks_.reset();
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
  db_ = std::make_shared<ProjectDatabase>(std::move(*db));
  locks_ = std::make_shared<HeldScanLocks>(db_, me_, stale_after_ms_);
  return true;
}

void ProjectReview::leaveScan() {
  heartbeat_->stop();
  // Uses the remembered name: this also runs while the window is being destroyed.
  if (db_ && shown_ >= 0 && holds_lock_) {
    const std::string& scan = shown_scan_;
    const double seconds = shown_since_.isValid() ? shown_since_.elapsed() / 1000.0 : 0.0;
    // Nothing to show an error in while the window goes: a lost time entry or a lock left to
    // turn stale (and be taken over) is the price of an unreachable database here.
    if (seconds > 0.0) (void)db_->addTimeSpent(scan, me_.user, seconds);
    (void)locks_->release(scan);
  }
  holds_lock_ = false;
  shown_ = -1;
  comments_for_ = -1;
}

void ProjectReview::lockScan(int index) {
  read_only_reason_.clear();
  lock_free_ = false;
  shown_scan_ = scanName(index);
  const std::string& scan = shown_scan_;
  auto attempt = locks_->acquire(scan);
  if (!attempt) {
    reportError(QString::fromStdString(attempt.message()));
  } else if (!attempt->acquired) {
    read_only_reason_ = tr("Read-only: %1 is being edited by %2. Editing and saving are off "
                           "until the lock is released.")
                            .arg(QString::fromStdString(scan),
                                 QString::fromStdString(describeLockOwner(attempt->holder->owner)));
    heartbeat_->start();  // asks whether the lock is free now
  } else {
    holds_lock_ = true;
    shown_since_.start();
    heartbeat_->start();
    if (attempt->taken_over) {
      window_->studioStatusBar()->setWarning(
          tr("took over the lock of %1 from %2 (%3)")
              .arg(QString::fromStdString(scan),
                   QString::fromStdString(describeLockOwner(attempt->taken_over->owner)),
                   QString::fromStdString(attempt->takeover_reason)));
    }
  }
  window_->session()->setReadOnly(read_only_reason_);
  showBanner();
}

void ProjectReview::showBanner() {
  if (!banner_) return;
  QString text = read_only_reason_;
  if (lock_free_) {
    text += tr(" It is free now: Try again to edit it.");
  }
  banner_label_->setText(text);
  banner_->setVisible(!read_only_reason_.isEmpty());
}

void ProjectReview::setHeartbeatIntervalMs(int ms) { heartbeat_->setInterval(ms); }

void ProjectReview::heartbeat() {
  if (!db_ || shown_ < 0) return;
  refreshColumns();  // states another process set since
  if (!holds_lock_) {
    checkLockFree();
    return;
  }
  if (auto s = locks_->heartbeat(shown_scan_); !s) {
    (void)locks_->release(shown_scan_);  // this window's hold; the row is someone else's now
    holds_lock_ = false;
    read_only_reason_ = QString::fromStdString(s.message());
    window_->session()->setReadOnly(read_only_reason_);
    showBanner();  // the timer goes on asking whether the lock comes free
  }
}

void ProjectReview::checkLockFree() {
  if (read_only_reason_.isEmpty()) return;
  auto holder = locks_->liveHolder(shown_scan_);
  if (!holder) {
    reportError(QString::fromStdString(holder.message()));
    return;
  }
  const bool free = !*holder;
  if (free == lock_free_) return;
  lock_free_ = free;
  showBanner();
  if (free) {
    window_->studioStatusBar()->setWarning(
        tr("%1 is free now: Try again (on the banner) to edit it")
            .arg(QString::fromStdString(shown_scan_)));
  }
}

bool ProjectReview::retryLock() {
  if (!db_ || shown_ < 0) return false;
  if (holds_lock_) return true;
  lockScan(shown_);
  if (!holds_lock_) {
    if (!read_only_reason_.isEmpty()) window_->studioStatusBar()->setWarning(read_only_reason_);
    return false;
  }
  // The holder may have saved the scan meanwhile: a scan without edits here shows their labels.
  // Edits made before a lost lock stay; their save asks about the changed file as usual.
  const AnnotationDocument* doc = window_->editing()->document();
  if (doc && !doc->isDirty()) {
    Result<bool> changed = doc->labelFileChangedOnDisk();
    if (!changed) {
      reportError(QString::fromStdString(changed.message()));
    } else if (*changed) {
      window_->session()->keepLabelsOnDisk();  // false: refused and reported there
    }
  }
  window_->studioStatusBar()->showMessage(
      tr("%1 is yours now: editing is on").arg(QString::fromStdString(shown_scan_)), 5000);
  return true;
}

void ProjectReview::onScanOpening(int index) {
  if (!ensureDatabase(false)) {
    window_->session()->setReadOnly({});
    return;
  }
  if (index != shown_) {
    leaveScan();
    shown_ = index;
    lockScan(index);
  } else {
    window_->session()->setReadOnly(read_only_reason_);  // the same scan reloaded: same lock
  }
}

void ProjectReview::onScanShown(int index) {
  if (!ensureDatabase(false)) return;
  if (index != shown_) onScanOpening(index);  // a database made since it opened
  if (comments_for_ != index) {
    comments_for_ = index;
    showComments(index);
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
  std::map<std::string, ScanNavigatorDock::SequenceProgress> progress;
  ScanNavigatorDock* navigator = window_->navigator();
  for (std::size_t i = 0; i < catalogue->size(); ++i) {
    const auto it = by_scan.find(catalogue->displayName(i));
    const ReviewState state = it == by_scan.end() ? ReviewState::kToDo : it->second->state;
    const auto person = [&](const std::optional<std::string> ScanReview::*field) {
      return it == by_scan.end() || !(it->second->*field)
                 ? QString()
                 : QString::fromStdString(*(it->second->*field));
    };
    navigator->setReview(i, reviewStateLabel(state), person(&ScanReview::assignee),
                         person(&ScanReview::reviewer));
    auto& counts = progress[catalogue->entry(i).sequence];
    counts.approved += state == ReviewState::kApproved;
    counts.labelled += state == ReviewState::kLabelled || state == ReviewState::kInReview ||
                       state == ReviewState::kApproved;
    ++counts.total;
  }
  for (const auto& [sequence, counts] : progress) navigator->setSequenceProgress(sequence, counts);
  emit reviewChanged();
}

void ProjectReview::showComments(int index) {
  auto comments = db_->comments(scanName(index));
  if (!comments) {
    reportError(QString::fromStdString(comments.message()));
    return;
  }
  comments_dock_->setComments(QString::fromStdString(scanName(index)), *comments);
  auto review = db_->review(scanName(index));
  if (!review || review->state != ReviewState::kRejected || comments->empty()) return;
  const ScanComment& last = comments->back();
  window_->studioStatusBar()->setWarning(
      tr("rejected by %1: %2")
          .arg(QString::fromStdString(last.author), QString::fromStdString(last.text)));
  comments_dock_->show();
  comments_dock_->raise();
  // The latest comment that pointed at something: its points and view.
  for (int row = comments_dock_->commentCount() - 1; row >= 0; --row) {
    const ScanComment& c = comments_dock_->comments()[static_cast<std::size_t>(row)];
    if (c.points.empty() && !c.camera) continue;
    comments_dock_->activate(row);
    break;
  }
}

void ProjectReview::restoreComment(const ScanComment& comment) {
  if (!comment.points.empty()) {
    window_->selection()->selectPoints(
        std::vector<int32_t>(comment.points.begin(), comment.points.end()));
  }
  if (comment.camera) {
    window_->cloudView()->setCamera(*comment.camera);
    window_->cloudView()->requestRender();
  }
}

std::vector<uint32_t> ProjectReview::selectedPoints() const {
  std::vector<uint32_t> points;
  for (int32_t p : window_->selection()->selectedPoints()) {
    if (p >= 0) points.push_back(static_cast<uint32_t>(p));
  }
  return points;
}

bool ProjectReview::setVerdict(ReviewState state, const QString& comment, ProjectRole role) {
  const int shown = window_->currentIndex();
  if (!ensureDatabase(true) || shown < 0) return false;
  if (shown_ != shown) onScanShown(shown);  // a database made just now: lock the scan first
  const std::string scan = scanName(shown_);
  // A rejection keeps the current selection and camera with its comment, in one transaction.
  std::vector<uint32_t> points;
  std::optional<CameraPose> camera;
  if (state == ReviewState::kRejected) {
    points = selectedPoints();
    camera = window_->cloudView()->currentCamera();
  }
  const Status s =
      db_->setState(scan, state, me_.user, role, comment.toStdString(), points, camera);
  if (!s) {
    reportError(QString::fromStdString(s.message()));
    return false;
  }
  window_->studioStatusBar()->showMessage(
      tr("%1 %2").arg(QString::fromStdString(scan), reviewStateLabel(state)), 5000);
  refreshColumns();
  showComments(shown_);
  return true;
}

bool ProjectReview::commentCurrent(const QString& text) {
  const int shown = window_->currentIndex();
  if (!ensureDatabase(true) || shown < 0) return false;
  if (shown_ != shown) onScanShown(shown);
  ScanComment comment;
  comment.scan = scanName(shown_);
  comment.author = me_.user;
  comment.text = text.toStdString();
  comment.points = selectedPoints();
  comment.camera = window_->cloudView()->currentCamera();
  if (auto id = db_->addComment(comment); !id) {
    reportError(QString::fromStdString(id.message()));
    return false;
  }
  showComments(shown_);
  comments_dock_->show();
  window_->studioStatusBar()->showMessage(
      tr("comment added to %1 (its %2 selected points and the view kept)")
          .arg(QString::fromStdString(comment.scan))
          .arg(comment.points.size()),
      5000);
  return true;
}

bool ProjectReview::setPerson(const std::vector<std::size_t>& indices, const QString& name,
                              bool reviewer) {
  if (!ensureDatabase(true) || indices.empty()) return false;
  const std::optional<std::string> person =
      name.isEmpty() ? std::nullopt : std::optional<std::string>(name.toStdString());
  for (std::size_t i : indices) {
    const std::string scan = scanName(static_cast<int>(i));
    if (scan.empty()) continue;
    const Status s = reviewer ? db_->setReviewer(scan, person, me_.user)
                              : db_->setAssignee(scan, person, me_.user);
    if (!s) {
      reportError(QString::fromStdString(s.message()));
      refreshColumns();
      return false;
    }
  }
  window_->studioStatusBar()->showMessage(
      (reviewer ? tr("reviewer of %1 scans: %2") : tr("%1 scans assigned to %2"))
          .arg(indices.size())
          .arg(name.isEmpty() ? tr("nobody") : name),
      5000);
  refreshColumns();
  return true;
}

bool ProjectReview::assignScans(const std::vector<std::size_t>& indices, const QString& assignee) {
  return setPerson(indices, assignee, false);
}

bool ProjectReview::setReviewerOf(const std::vector<std::size_t>& indices,
                                  const QString& reviewer) {
  return setPerson(indices, reviewer, true);
}

bool ProjectReview::approveCurrent(const QString& comment) {
  return setVerdict(ReviewState::kApproved, comment, ProjectRole::kReviewer);
}

bool ProjectReview::rejectCurrent(const QString& comment) {
  return setVerdict(ReviewState::kRejected, comment, ProjectRole::kReviewer);
}

bool ProjectReview::markCurrent(ReviewState state, const QString& comment) {
  return setVerdict(state, comment, ProjectRole::kAnnotator);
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

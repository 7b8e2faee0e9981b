#pragma once
// The studio's side of the project database (model/workflow/ProjectDatabase): for an open
// dataset it fills the navigator's review and assignee columns and per-sequence progress, locks
// the scan on screen (heartbeat while shown, released on leaving it), shows a read-only banner
// and makes the scan read-only (every edit and save refused) while another process holds the
// lock, adds the time a scan was shown to its editing time, lists the scan's comments in a dock
// (a click restores a comment's point selection and camera; a rejected scan opens with them),
// assigns the scans selected in the navigator (context menu), and adds Review -> Approve /
// Reject / Comment (with the current selection and camera) and next scan to do / to review. Opening
// a dataset uses DATASET/lps-project.sqlite only when it exists; the first review action creates
// it. Review -> Mark scan as sets the annotator's states; Review -> Your name... the user name. A
// database error is shown once; the labels are never touched by it.
// While the scan on screen is read-only, each heartbeat asks whether its lock is free now (the
// holder let go, or its lock went stale) and the banner then says so; the banner's "Try again"
// asks for the lock again, and a scan taken without edits reloads the labels its holder saved.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <string>

#include "model/workflow/HeldScanLocks.h"
#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/ReviewQueue.h"
#include "model/workflow/ScanLocks.h"

class QAction;
class QLabel;
class QMenu;
class QTimer;
class QToolBar;

namespace lps {

class StudioHost;
class ScanCommentsDock;

class ProjectReview : public QObject {
  Q_OBJECT
 public:
  explicit ProjectReview(StudioHost* window);
  ~ProjectReview() override;

  // Adds the controller and its banner to the window and its entries to `review_menu`.
  static ProjectReview* install(StudioHost* window, QMenu* review_menu);
  static ProjectReview* of(StudioHost* window);  // the installed one, or null

  // Who acts (default: $LPS_USER or the login name) and when a silent lock counts as stale.
  void setUser(const std::string& user);
  void setStaleAfterMs(int64_t ms);
  // The scan locks this process holds in the open dataset's database, for other windows of the
  // process that edit its scans (aggregation): one count per holder, one row per scan. Null
  // without a database.
  std::shared_ptr<HeldScanLocks> scanLocks();

  // The annotator's states of the scan on screen (to do, in progress, labelled, in review),
  // acting as annotator; an approved scan refuses them (model/workflow/ReviewState.h).
  bool markCurrent(ReviewState state, const QString& comment = {});
  // The name locks, events and comments carry from now on (Review -> Your name...); the scan on
  // screen is locked again under it.
  QString userName() const { return QString::fromStdString(me_.user); }

  bool approveCurrent(const QString& comment);
  // Rejects with the comment, the current point selection and the 3D view's camera.
  bool rejectCurrent(const QString& comment);
  // A comment on the scan on screen with the current selection and camera; no state change.
  bool commentCurrent(const QString& comment);
  // Sets (empty name: clears) the assignee / reviewer of catalogue scans `indices`.
  bool assignScans(const std::vector<std::size_t>& indices, const QString& assignee);
  bool setReviewerOf(const std::vector<std::size_t>& indices, const QString& reviewer);
  // Restores a comment's point selection and camera on the scan on screen.
  void restoreComment(const ScanComment& comment);
  ScanCommentsDock* commentsDock() const { return comments_dock_; }
  // Shows the next scan needing `work`; false when there is none.
  bool showNext(ReviewWork work);

  // "Try again" on the banner: asks for the lock of the read-only scan on screen again. Taken:
  // the scan is editable, and when it has no edits and its label file changed meanwhile it
  // takes the file's labels (EditingSession::keepLabelsOnDisk). True when the lock is held now.
  bool retryLock();
  // Whether the last heartbeat found the lock of the read-only scan on screen free.
  bool lockIsFree() const { return lock_free_; }
  QAction* retryAction() const { return retry_; }
  // How often the lock is beaten or, while read-only, asked after (default kDefaultHeartbeatMs).
  void setHeartbeatIntervalMs(int ms);

  bool hasDatabase() const { return db_ != nullptr; }
  bool isReadOnly() const { return !read_only_reason_.isEmpty(); }
  QString bannerText() const;
  QString lastError() const { return last_error_; }

 signals:
  void reviewChanged();

 private:
  void onScanOpening(int index);  // locks it: the document opens read-only when refused
  void onScanShown(int index);    // its comments and the columns
  bool ensureDatabase(bool create);
  void leaveScan();
  void lockScan(int index);
  void heartbeat();
  // While read-only: whether the lock is free now; the banner says so when that changes.
  void checkLockFree();
  void showBanner();
  void refreshColumns();
  void showComments(int index);
  bool setVerdict(ReviewState state, const QString& comment, ProjectRole role);
  bool setPerson(const std::vector<std::size_t>& indices, const QString& name, bool reviewer);
  // The selection and camera a comment written now keeps.
  std::vector<uint32_t> selectedPoints() const;
  std::string scanName(int index) const;
  void reportError(const QString& message);

  StudioHost* window_;
  std::shared_ptr<ProjectDatabase> db_;
  std::shared_ptr<HeldScanLocks> locks_;  // on db_
  std::string db_for_;                    // the catalogue path db_ (or the last failure) belongs to
  UserIdentity me_;
  int64_t stale_after_ms_ = kDefaultStaleLockMs;
  int shown_ = -1;
  int comments_for_ = -1;   // the scan whose comments the dock shows
  std::string shown_scan_;  // "NN/NNNNNN" of shown_
  bool holds_lock_ = false;
  QElapsedTimer shown_since_;
  QTimer* heartbeat_;
  QToolBar* banner_ = nullptr;
  QLabel* banner_label_ = nullptr;
  QAction* retry_ = nullptr;
  bool lock_free_ = false;
  ScanCommentsDock* comments_dock_ = nullptr;
  QString read_only_reason_;
  QString last_error_;
};

}  // namespace lps

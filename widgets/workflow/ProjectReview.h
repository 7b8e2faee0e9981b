#pragma once
// The studio's side of the project database (model/workflow/ProjectDatabase): for an open
// dataset it fills the navigator's review and assignee columns and per-sequence progress, locks
// the scan on screen (heartbeat while shown, released on leaving it), shows a read-only banner
// and refuses saves while another process holds the lock, adds the time a scan was shown to
// its editing time, shows a rejected scan's comments and selects their points, and adds
// Review -> Approve / Reject (with a comment and the current selection) and next scan to do /
// to review. Opening a dataset uses DATASET/lps-project.sqlite only when it exists; the first
// review action creates it. A database error is shown once; the labels are never touched by it.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <string>

#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/ReviewQueue.h"
#include "model/workflow/ScanLocks.h"

class QLabel;
class QTimer;
class QToolBar;

namespace lps {

class MainWindow;

class ProjectReview : public QObject {
  Q_OBJECT
 public:
  explicit ProjectReview(MainWindow* window);
  ~ProjectReview() override;

  // Adds the controller, its banner and its Review menu entries to the window.
  static ProjectReview* install(MainWindow* window);
  static ProjectReview* of(MainWindow* window);  // the installed one, or null

  // Who acts (default: $LPS_USER or the login name) and when a silent lock counts as stale.
  void setUser(const std::string& user);
  void setStaleAfterMs(int64_t ms) { stale_after_ms_ = ms; }

  bool approveCurrent(const QString& comment);
  // Rejects with the comment and the current point selection.
  bool rejectCurrent(const QString& comment);
  // Shows the next scan needing `work`; false when there is none.
  bool showNext(ReviewWork work);

  bool hasDatabase() const { return db_.has_value(); }
  bool isReadOnly() const { return !read_only_reason_.isEmpty(); }
  QString bannerText() const;
  QString lastError() const { return last_error_; }

 signals:
  void reviewChanged();

 private:
  void onScanShown(int index);
  bool ensureDatabase(bool create);
  void leaveScan();
  void lockScan(int index);
  void heartbeat();
  void refreshColumns();
  void showRejection(int index);
  bool setVerdict(ReviewState state, const QString& comment);
  std::string scanName(int index) const;
  void reportError(const QString& message);

  MainWindow* window_;
  std::optional<ProjectDatabase> db_;
  std::string db_for_;  // the catalogue path db_ (or the last failure) belongs to
  UserIdentity me_;
  int64_t stale_after_ms_ = kDefaultStaleLockMs;
  int shown_ = -1;
  std::string shown_scan_;  // "NN/NNNNNN" of shown_
  bool holds_lock_ = false;
  QElapsedTimer shown_since_;
  QTimer* heartbeat_;
  QToolBar* banner_ = nullptr;
  QLabel* banner_label_ = nullptr;
  QString read_only_reason_;
  QString last_error_;
};

}  // namespace lps

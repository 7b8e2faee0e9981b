#pragma once
// The scan locks one process holds in one project database, counted per holder. The main window
// and the aggregated window of one studio process act under one identity, so they share one lock
// row per scan: a scan both edit is taken once (the second acquire only refreshes it), and the
// row is deleted only when the last holder lets go, so that closing one window never drops the
// lock the other still edits under. Taking, refreshing and the stale takeover are
// model/workflow/ScanLocks.h's; this class only counts.
//
// Holds the database shared: a window may keep its locks after the main window switched to
// another dataset. Not thread safe (the UI thread).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "model/core/Result.h"
#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/ScanLocks.h"
#include "model/workflow/UserIdentity.h"

namespace lps {

class HeldScanLocks {
 public:
  HeldScanLocks(std::shared_ptr<ProjectDatabase> db, UserIdentity me,
                int64_t stale_after_ms = kDefaultStaleLockMs);

  ProjectDatabase& database() { return *db_; }
  const UserIdentity& identity() const { return me_; }
  void setStaleAfterMs(int64_t ms) { stale_after_ms_ = ms; }

  // acquireScanLock; when it is acquired, one more hold of the scan (to give back with release).
  Result<ScanLockAttempt> acquire(const std::string& scan);
  // One hold fewer; the lock row goes with the last. A scan not held changes nothing.
  Status release(const std::string& scan);
  // Refreshes the heartbeat; fails when the lock is no longer this process's (taken over).
  Status heartbeat(const std::string& scan);
  // Who would refuse this process the scan now (liveScanLockHolder); nothing when it is free.
  Result<std::optional<ScanLock>> liveHolder(const std::string& scan) const;
  // How many holders this process has for the scan.
  int holds(const std::string& scan) const;
  std::vector<std::string> heldScans() const;

 private:
  std::shared_ptr<ProjectDatabase> db_;
  UserIdentity me_;
  int64_t stale_after_ms_;
  std::map<std::string, int> holds_;
};

}  // namespace lps

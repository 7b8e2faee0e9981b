#pragma once
// Scan locks in the project database: the process editing a scan holds a lock row (user, host,
// pid, heartbeat); a second process sees who holds it and opens the scan read-only. The holder
// refreshes the heartbeat while it edits; a lock whose heartbeat is older than the stale timeout
// (its owner died or lost the drive) is taken over, and so is, at once, a lock held by a process
// of this host that no longer runs; the takeover is recorded in the history.

#include <cstdint>
#include <optional>
#include <string>

#include "model/core/Result.h"
#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/UserIdentity.h"

namespace lps {

struct ScanLock {
  std::string scan;
  UserIdentity owner;
  int64_t acquired_ms = 0;
  int64_t heartbeat_ms = 0;
};

struct ScanLockAttempt {
  bool acquired = false;
  std::optional<ScanLock> holder;      // refused: who holds the scan
  std::optional<ScanLock> taken_over;  // acquired by replacing this stale lock
  std::string takeover_reason;         // "its process has ended", "silent for 61 s"
};

// A heartbeat older than this marks a lock as stale (the holder beats every 10 s).
constexpr int64_t kDefaultStaleLockMs = 60000;
constexpr int64_t kDefaultHeartbeatMs = 10000;

// "alice on host-a (pid 1234)".
std::string describeLockOwner(const UserIdentity& owner);

// Takes the lock, refreshes it when `me` holds it already, or takes over a stale one: silent
// for longer than `stale_after_ms`, or held by a process of `me.host` that has ended (a pid that
// was reused since counts as running: the timeout still applies then).
Result<ScanLockAttempt> acquireScanLock(ProjectDatabase& db, const std::string& scan,
                                        const UserIdentity& me,
                                        int64_t stale_after_ms = kDefaultStaleLockMs);
// Refreshes the heartbeat; fails when `me` no longer holds the lock (it was taken over).
Status heartbeatScanLock(ProjectDatabase& db, const std::string& scan, const UserIdentity& me);
// Drops the lock when `me` holds it (nothing happens otherwise).
Status releaseScanLock(ProjectDatabase& db, const std::string& scan, const UserIdentity& me);
// The holder that would refuse `me` the scan now (acquireScanLock's rule: another owner, alive
// and not stale), without writing; nothing when `me` could take it (free, its own, or stale).
// For a read-only window to tell its user that the scan is free now.
Result<std::optional<ScanLock>> liveScanLockHolder(const ProjectDatabase& db,
                                                   const std::string& scan, const UserIdentity& me,
                                                   int64_t stale_after_ms = kDefaultStaleLockMs);
Result<std::optional<ScanLock>> scanLockHolder(const ProjectDatabase& db, const std::string& scan);

}  // namespace lps

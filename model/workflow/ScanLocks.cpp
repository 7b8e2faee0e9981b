#include "model/workflow/ScanLocks.h"

namespace lps {
namespace {

bool sameOwner(const UserIdentity& a, const UserIdentity& b) {
  return a.user == b.user && a.host == b.host && a.pid == b.pid;
}

Result<std::optional<ScanLock>> readLock(const SqliteConnection& connection,
                                         const std::string& scan) {
  auto statement = connection.prepare(
      "SELECT user, host, pid, acquired_ms, heartbeat_ms FROM locks WHERE scan = ?");
  if (!statement) return statement.error();
  statement->bind(1, scan);
  auto row = statement->step("cannot read the lock of " + scan);
  if (!row) return row.error();
  if (!*row) return std::optional<ScanLock>();
  ScanLock lock;
  lock.scan = scan;
  lock.owner = {statement->text(0), statement->text(1), statement->integer(2)};
  lock.acquired_ms = statement->integer(3);
  lock.heartbeat_ms = statement->integer(4);
  return std::optional<ScanLock>(lock);
}

// Why `me` may take `held` over at `now`; empty while its holder is alive.
std::string takeoverReason(const ScanLock& held, const UserIdentity& me, int64_t now,
                           int64_t stale_after_ms) {
  if (held.owner.host == me.host && !processIsRunning(held.owner.pid)) {
    return "its process has ended";
  }
  if (now - held.heartbeat_ms > stale_after_ms) {
    return "silent for " + std::to_string((now - held.heartbeat_ms) / 1000) + " s";
  }
  return {};
}

}  // namespace

std::string describeLockOwner(const UserIdentity& owner) {
  return owner.user + " on " + owner.host + " (pid " + std::to_string(owner.pid) + ")";
}

Result<ScanLockAttempt> acquireScanLock(ProjectDatabase& db, const std::string& scan,
                                        const UserIdentity& me, int64_t stale_after_ms) {
  const std::string what = "cannot lock " + scan;
  auto transaction = SqliteTransaction::begin(db.connection(), what);
  if (!transaction) return transaction.error();
  auto existing = readLock(db.connection(), scan);
  if (!existing) return existing.error();
  const int64_t now = db.now();
  ScanLockAttempt attempt;
  int64_t acquired_ms = now;
  if (*existing) {
    const ScanLock& held = **existing;
    if (sameOwner(held.owner, me)) {
      acquired_ms = held.acquired_ms;
    } else {
      attempt.takeover_reason = takeoverReason(held, me, now, stale_after_ms);
      if (attempt.takeover_reason.empty()) {
        attempt.holder = held;
        return attempt;  // the transaction rolls back: nothing was written
      }
      attempt.taken_over = held;
      const std::string detail =
          "from " + describeLockOwner(held.owner) + ", " + attempt.takeover_reason;
      if (auto s = db.recordEvent(scan, me.user, "lock_taken_over", detail); !s) return s.error();
    }
  }
  auto upsert = db.connection().prepare(
      "INSERT OR REPLACE INTO locks(scan, user, host, pid, acquired_ms, heartbeat_ms) "
      "VALUES (?, ?, ?, ?, ?, ?)");
  if (!upsert) return upsert.error();
  if (auto s = upsert->bind(1, scan)
                   .bind(2, me.user)
                   .bind(3, me.host)
                   .bind(4, me.pid)
                   .bind(5, acquired_ms)
                   .bind(6, now)
                   .run(what);
      !s) {
    return s.error();
  }
  if (auto s = (*transaction)->commit(); !s) return s.error();
  attempt.acquired = true;
  return attempt;
}

Status heartbeatScanLock(ProjectDatabase& db, const std::string& scan, const UserIdentity& me) {
  auto update = db.connection().prepare(
      "UPDATE locks SET heartbeat_ms = ? WHERE scan = ? AND user = ? AND host = ? AND pid = ?");
  if (!update) return update.error();
  if (auto s = update->bind(1, db.now())
                   .bind(2, scan)
                   .bind(3, me.user)
                   .bind(4, me.host)
                   .bind(5, me.pid)
                   .run("cannot refresh the lock of " + scan);
      !s) {
    return s;
  }
  auto changed = db.connection().queryInt("SELECT changes()", "cannot refresh the lock");
  if (!changed) return changed.error();
  if (*changed == 0) {
    auto holder = readLock(db.connection(), scan);
    const std::string who = holder && *holder ? describeLockOwner((*holder)->owner) : "nobody";
    return badInput(scan + ": the lock is no longer yours (now held by " + who +
                    "); save a copy and reopen the scan");
  }
  return Status::ok();
}

Status releaseScanLock(ProjectDatabase& db, const std::string& scan, const UserIdentity& me) {
  auto remove = db.connection().prepare(
      "DELETE FROM locks WHERE scan = ? AND user = ? AND host = ? AND pid = ?");
  if (!remove) return remove.error();
  return remove->bind(1, scan)
      .bind(2, me.user)
      .bind(3, me.host)
      .bind(4, me.pid)
      .run("cannot release the lock of " + scan);
}

Result<std::optional<ScanLock>> liveScanLockHolder(const ProjectDatabase& db,
                                                   const std::string& scan, const UserIdentity& me,
                                                   int64_t stale_after_ms) {
  auto held = readLock(db.connection(), scan);
  if (!held) return held.error();
  if (!*held || sameOwner((*held)->owner, me) ||
      !takeoverReason(**held, me, db.now(), stale_after_ms).empty()) {
    return std::optional<ScanLock>();
  }
  return held;
}

Result<std::optional<ScanLock>> scanLockHolder(const ProjectDatabase& db, const std::string& scan) {
  return readLock(db.connection(), scan);
}

}  // namespace lps

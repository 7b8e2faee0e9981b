#include "model/workflow/HeldScanLocks.h"

namespace lps {

HeldScanLocks::HeldScanLocks(std::shared_ptr<ProjectDatabase> db, UserIdentity me,
                             int64_t stale_after_ms)
    : db_(std::move(db)), me_(std::move(me)), stale_after_ms_(stale_after_ms) {}

Result<ScanLockAttempt> HeldScanLocks::acquire(const std::string& scan) {
  // Asked of the database even when held: a lock taken over meanwhile is refused, not counted.
  auto attempt = acquireScanLock(*db_, scan, me_, stale_after_ms_);
  if (attempt && attempt->acquired) ++holds_[scan];
  return attempt;
}

Status HeldScanLocks::release(const std::string& scan) {
  const auto it = holds_.find(scan);
  if (it == holds_.end()) return Status::ok();
  if (--it->second > 0) return Status::ok();
  holds_.erase(it);
  return releaseScanLock(*db_, scan, me_);
}

Status HeldScanLocks::heartbeat(const std::string& scan) {
  return heartbeatScanLock(*db_, scan, me_);
}

Result<std::optional<ScanLock>> HeldScanLocks::liveHolder(const std::string& scan) const {
  return liveScanLockHolder(*db_, scan, me_, stale_after_ms_);
}

int HeldScanLocks::holds(const std::string& scan) const {
  const auto it = holds_.find(scan);
  return it == holds_.end() ? 0 : it->second;
}

std::vector<std::string> HeldScanLocks::heldScans() const {
  std::vector<std::string> scans;
  for (const auto& [scan, count] : holds_) scans.push_back(scan);
  return scans;
}

}  // namespace lps

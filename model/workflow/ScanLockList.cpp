#include "model/workflow/ScanLockList.h"

#include <string>

namespace lps {

Result<std::vector<ScanLock>> allScanLocks(const ProjectDatabase& db) {
  auto statement = db.connection().prepare("SELECT scan FROM locks ORDER BY scan");
  if (!statement) return statement.error();
  std::vector<std::string> scans;
  for (;;) {
    auto row = statement->step("cannot list the scan locks");
    if (!row) return row.error();
    if (!*row) break;
    scans.push_back(statement->text(0));
  }
  // Few scans are locked at a time: each is read by the one reader of a lock row.
  std::vector<ScanLock> locks;
  for (const std::string& scan : scans) {
    auto holder = scanLockHolder(db, scan);
    if (!holder) return holder.error();
    if (*holder) locks.push_back(**holder);  // released between the two reads: not listed
  }
  return locks;
}

}  // namespace lps

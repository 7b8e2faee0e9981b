// A second process for the project database tests (tests/workflow/ChildProcess.h drives it):
//   workflow_probe hold DB SCAN USER [HOST]
//                                      lock SCAN, say "acquired" or "refused <holder>", then obey
//                                      stdin lines "heartbeat" and "release" until EOF; HOST
//                                      names the lock's host instead of this one
//   workflow_probe open-write DB N     one transaction of N comments, say "writing" before the
//                                      commit and wait there (to be killed)
//   workflow_probe churn DB SCAN       commit 1 s of editing time per transaction, forever,
//                                      saying "committed K" after each (to be killed)

#include <signal.h>
#include <unistd.h>

#include <iostream>
#include <string>

#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/ScanLocks.h"

namespace {

int fail(const lps::Error& error) {
  std::cout << "error " << error.message << std::endl;
  return 1;
}

int hold(lps::ProjectDatabase& db, const std::string& scan, const std::string& user,
         const std::string& host) {
  lps::UserIdentity me = lps::currentIdentity(user);
  if (!host.empty()) me.host = host;
  auto attempt = lps::acquireScanLock(db, scan, me);
  if (!attempt) return fail(attempt.error());
  if (!attempt->acquired) {
    std::cout << "refused " << lps::describeLockOwner(attempt->holder->owner) << std::endl;
    return 0;
  }
  std::cout << "acquired" << std::endl;
  std::string command;
  while (std::getline(std::cin, command)) {
    if (command == "heartbeat") {
      auto s = lps::heartbeatScanLock(db, scan, me);
      std::cout << (s ? std::string("ok") : "error " + s.message()) << std::endl;
    } else if (command == "release") {
      auto s = lps::releaseScanLock(db, scan, me);
      std::cout << (s ? std::string("released") : "error " + s.message()) << std::endl;
    }
  }
  return 0;
}

int openWrite(lps::ProjectDatabase& db, int count) {
  auto& c = db.connection();
  // A tiny page cache makes SQLite spill the open transaction into the WAL before the commit.
  if (auto s = c.exec("PRAGMA cache_size = 4", "cache"); !s) return fail(s.error());
  auto transaction = lps::SqliteTransaction::begin(c, "probe");
  if (!transaction) return fail(transaction.error());
  const std::string padding(200, 'x');
  for (int i = 0; i < count; ++i) {
    auto insert = c.prepare(
        "INSERT INTO comments(scan, author, text, created_ms) VALUES ('00/000001', 'probe', ?, 0)");
    if (!insert) return fail(insert.error());
    if (auto s = insert->bind(1, "uncommitted " + std::to_string(i) + padding).run("insert"); !s) {
      return fail(s.error());
    }
  }
  std::cout << "writing" << std::endl;
  for (;;) ::pause();
}

int churn(lps::ProjectDatabase& db, const std::string& scan) {
  for (long k = 1;; ++k) {
    if (auto s = db.addTimeSpent(scan, "probe", 1.0); !s) return fail(s.error());
    std::cout << "committed " << k << std::endl;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: workflow_probe hold|open-write|churn DB ...\n";
    return 2;
  }
  const std::string command = argv[1];
  auto db = lps::ProjectDatabase::open(argv[2]);
  if (!db) return fail(db.error());
  if (command == "hold" && (argc == 5 || argc == 6)) {
    return hold(*db, argv[3], argv[4], argc == 6 ? argv[5] : "");
  }
  if (command == "open-write" && argc == 4) return openWrite(*db, std::stoi(argv[3]));
  if (command == "churn" && argc == 4) return churn(*db, argv[3]);
  std::cerr << "workflow_probe: bad arguments\n";
  return 2;
}

// The project database across real processes (tests/workflow/workflow_probe): a writer killed
// with SIGKILL leaves a consistent file, and scan locks between two processes, including the
// takeover of a dead holder's stale lock (at once on this host, after the timeout from another
// host). Time for staleness is moved with an injected clock.

#include <gtest/gtest.h>
#include <signal.h>

#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/ScanLocks.h"
#include "tests/support/TestData.h"
#include "tests/workflow/ChildProcess.h"

namespace lps {
namespace {

std::string probe() { return test::binaryPath("tests/workflow/workflow_probe"); }

ProjectDatabase openOrDie(const std::string& path, ProjectDatabaseOptions options = {}) {
  auto db = ProjectDatabase::open(path, std::move(options));
  EXPECT_TRUE(db.isOk()) << db.message();
  return std::move(db).value();
}

int64_t count(ProjectDatabase& db, const std::string& sql) {
  auto v = db.connection().queryInt(sql, "test");
  EXPECT_TRUE(v.isOk()) << v.message();
  return v.isOk() ? *v : -1;
}

std::string integrity(ProjectDatabase& db) {
  auto check = db.connection().prepare("PRAGMA integrity_check");
  EXPECT_TRUE(check.isOk());
  EXPECT_TRUE(check->step("check").value());
  return check->text(0);
}

TEST(DatabaseProcesses, KillDuringAnOpenTransactionKeepsOnlyCommittedRows) {
  test::TempDir dir;
  const std::string path = dir.file("p.sqlite");
  {
    ProjectDatabase db = openOrDie(path);
    ASSERT_TRUE(db.setState("00/000001", ReviewState::kLabelled, "alice", ProjectRole::kAnnotator,
                            "committed before the crash"));
  }
  test::ChildProcess writer({probe(), "open-write", path, "3000"});
  ASSERT_TRUE(writer.started());
  ASSERT_EQ(writer.readLine(), "writing");
  // The uncommitted transaction is in the WAL by now (the probe's cache holds 4 pages).
  EXPECT_GT(std::filesystem::file_size(path + "-wal"), 100000u);
  writer.kill(SIGKILL);
  EXPECT_EQ(writer.wait(), 128 + SIGKILL);

  ProjectDatabase db = openOrDie(path);
  EXPECT_EQ(integrity(db), "ok");
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM comments"), 1);
  EXPECT_EQ(db.comments("00/000001")->front().text, "committed before the crash");
  EXPECT_EQ(db.review("00/000001")->state, ReviewState::kLabelled);
  // And it takes writes again.
  EXPECT_TRUE(db.setState("00/000001", ReviewState::kInReview, "alice", ProjectRole::kAnnotator));
}

TEST(DatabaseProcesses, KillAmidStreamOfCommitsLeavesEveryTransactionWholeOrAbsent) {
  test::TempDir dir;
  const std::string path = dir.file("p.sqlite");
  { openOrDie(path); }
  test::ChildProcess writer({probe(), "churn", path, "03/000009"});
  ASSERT_TRUE(writer.started());
  std::string line;
  for (int i = 0; i < 50; ++i) line = writer.readLine();
  ASSERT_EQ(line, "committed 50");
  writer.kill(SIGKILL);
  EXPECT_EQ(writer.wait(), 128 + SIGKILL);

  ProjectDatabase db = openOrDie(path);
  EXPECT_EQ(integrity(db), "ok");
  // Each transaction adds 1 s and one event: a torn one would break the equality.
  const int64_t events = count(db, "SELECT COUNT(*) FROM events WHERE action = 'time'");
  EXPECT_GE(events, 50);
  EXPECT_DOUBLE_EQ(db.review("03/000009")->seconds_spent, static_cast<double>(events));
}

TEST(DatabaseProcesses, SecondProcessIsRefusedWhileTheFirstHoldsTheLock) {
  test::TempDir dir;
  const std::string path = dir.file("p.sqlite");
  ProjectDatabase db = openOrDie(path);
  test::ChildProcess alice({probe(), "hold", path, "00/000005", "alice"});
  ASSERT_EQ(alice.readLine(), "acquired");

  const UserIdentity me = currentIdentity("bob");
  auto attempt = acquireScanLock(db, "00/000005", me);
  ASSERT_TRUE(attempt.isOk()) << attempt.message();
  EXPECT_FALSE(attempt->acquired);
  ASSERT_TRUE(attempt->holder);
  EXPECT_EQ(attempt->holder->owner.user, "alice");
  EXPECT_EQ(attempt->holder->owner.pid, alice.pid());
  EXPECT_EQ(attempt->holder->owner.host, me.host);
  // Another scan is free.
  EXPECT_TRUE(acquireScanLock(db, "00/000006", me)->acquired);

  // A third process sees the same holder.
  test::ChildProcess carol({probe(), "hold", path, "00/000005", "carol"});
  EXPECT_EQ(carol.readLine(),
            "refused alice on " + me.host + " (pid " + std::to_string(alice.pid()) + ")");

  alice.writeLine("heartbeat");
  EXPECT_EQ(alice.readLine(), "ok");
  alice.writeLine("release");
  EXPECT_EQ(alice.readLine(), "released");
  attempt = acquireScanLock(db, "00/000005", me);
  EXPECT_TRUE(attempt->acquired);
  EXPECT_FALSE(attempt->taken_over);
  alice.closeStdin();
  EXPECT_EQ(alice.wait(), 0);
}

TEST(DatabaseProcesses, LockOfAKilledHolderOnAnotherHostIsTakenOverOnlyAfterTheStaleTimeout) {
  test::TempDir dir;
  const std::string path = dir.file("p.sqlite");
  auto now = std::make_shared<int64_t>(systemMillis());
  ProjectDatabase db = openOrDie(path, ProjectDatabaseOptions().withClock([now] { return *now; }));
  // Its lock names another host: whether its pid runs there cannot be seen from here.
  test::ChildProcess alice({probe(), "hold", path, "00/000005", "alice", "host-elsewhere"});
  ASSERT_EQ(alice.readLine(), "acquired");
  const pid_t alice_pid = alice.pid();
  alice.kill(SIGKILL);
  EXPECT_EQ(alice.wait(), 128 + SIGKILL);

  const UserIdentity me = currentIdentity("bob");
  const int64_t stale_ms = 60000;
  // Just inside the timeout (the probe beat at most a few seconds before our "now"): refused.
  auto holder = scanLockHolder(db, "00/000005");
  ASSERT_TRUE(holder.isOk() && *holder);
  *now = (*holder)->heartbeat_ms + stale_ms;
  auto attempt = acquireScanLock(db, "00/000005", me, stale_ms);
  ASSERT_TRUE(attempt.isOk()) << attempt.message();
  EXPECT_FALSE(attempt->acquired);

  *now += 1;
  attempt = acquireScanLock(db, "00/000005", me, stale_ms);
  ASSERT_TRUE(attempt.isOk()) << attempt.message();
  EXPECT_TRUE(attempt->acquired);
  ASSERT_TRUE(attempt->taken_over);
  EXPECT_EQ(attempt->taken_over->owner.user, "alice");
  EXPECT_EQ(attempt->taken_over->owner.pid, alice_pid);
  auto events = db.events("00/000005");
  ASSERT_EQ(events->size(), 1u);
  EXPECT_EQ(events->front().action, "lock_taken_over");
  EXPECT_EQ(events->front().user, "bob");
  EXPECT_NE(events->front().detail.find("from alice on "), std::string::npos);
  EXPECT_NE(events->front().detail.find("silent for 60 s"), std::string::npos)
      << events->front().detail;
  EXPECT_EQ((*scanLockHolder(db, "00/000005"))->owner.user, "bob");
}

TEST(DatabaseProcesses, LockOfAKilledHolderOnThisHostIsTakenOverAtOnce) {
  test::TempDir dir;
  const std::string path = dir.file("p.sqlite");
  auto now = std::make_shared<int64_t>(systemMillis());
  ProjectDatabase db = openOrDie(path, ProjectDatabaseOptions().withClock([now] { return *now; }));
  test::ChildProcess alice({probe(), "hold", path, "00/000005", "alice"});
  ASSERT_EQ(alice.readLine(), "acquired");
  const UserIdentity bob = currentIdentity("bob");
  // While alice's process runs, her fresh lock holds.
  auto attempt = acquireScanLock(db, "00/000005", bob);
  ASSERT_TRUE(attempt.isOk()) << attempt.message();
  EXPECT_FALSE(attempt->acquired);
  const pid_t alice_pid = alice.pid();
  alice.kill(SIGKILL);
  EXPECT_EQ(alice.wait(), 128 + SIGKILL);  // reaped: the pid is gone, not a zombie
  EXPECT_FALSE(processIsRunning(alice_pid));

  // Same clock reading (no time has passed for the timeout): taken over because the pid ended.
  attempt = acquireScanLock(db, "00/000005", bob);
  ASSERT_TRUE(attempt.isOk()) << attempt.message();
  EXPECT_TRUE(attempt->acquired);
  ASSERT_TRUE(attempt->taken_over);
  EXPECT_EQ(attempt->taken_over->owner.pid, alice_pid);
  EXPECT_EQ(attempt->takeover_reason, "its process has ended");
  auto events = db.events("00/000005");
  ASSERT_EQ(events->size(), 1u);
  EXPECT_EQ(events->front().action, "lock_taken_over");
  EXPECT_EQ(events->front().detail, "from alice on " + bob.host + " (pid " +
                                        std::to_string(alice_pid) + "), its process has ended");
  EXPECT_EQ((*scanLockHolder(db, "00/000005"))->owner.user, "bob");
}

TEST(DatabaseProcesses, HeartbeatAfterATakeoverTellsTheOldHolder) {
  test::TempDir dir;
  const std::string path = dir.file("p.sqlite");
  auto now = std::make_shared<int64_t>(1'000'000);
  ProjectDatabase db = openOrDie(path, ProjectDatabaseOptions().withClock([now] { return *now; }));
  const UserIdentity alice{"alice", "host-a", 11}, bob{"bob", "host-b", 22};
  ASSERT_TRUE(acquireScanLock(db, "00/000001", alice, 1000)->acquired);
  *now += 500;
  ASSERT_TRUE(heartbeatScanLock(db, "00/000001", alice));
  *now += 1000;  // 1000 ms after the beat: not yet stale
  EXPECT_FALSE(acquireScanLock(db, "00/000001", bob, 1000)->acquired);
  *now += 1;
  ASSERT_TRUE(acquireScanLock(db, "00/000001", bob, 1000)->acquired);
  auto s = heartbeatScanLock(db, "00/000001", alice);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("no longer yours (now held by bob on host-b (pid 22))"),
            std::string::npos)
      << s.message();
  // Releasing someone else's lock does nothing.
  ASSERT_TRUE(releaseScanLock(db, "00/000001", alice));
  EXPECT_EQ((*scanLockHolder(db, "00/000001"))->owner.user, "bob");
  // Re-acquiring one's own lock keeps its start time.
  *now += 10;
  auto again = acquireScanLock(db, "00/000001", bob, 1000);
  EXPECT_TRUE(again->acquired);
  EXPECT_EQ((*scanLockHolder(db, "00/000001"))->acquired_ms, 1'001'501);
  EXPECT_EQ((*scanLockHolder(db, "00/000001"))->heartbeat_ms, 1'001'511);
}

}  // namespace
}  // namespace lps

// The counted scan locks of one process (model/workflow/HeldScanLocks): the main window and the
// aggregated window of one studio share one lock row per scan, which goes only with the last
// holder; another identity is refused meanwhile; a lock taken over is not counted and its old
// holder's release leaves the new holder's row alone; a read-only window asking whether a scan
// is free now gets acquire's answer without writing.

#include <gtest/gtest.h>
#include <unistd.h>

#include "model/workflow/HeldScanLocks.h"
#include "model/workflow/ProjectDatabase.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

std::shared_ptr<ProjectDatabase> openShared(const std::string& path, WorkflowClock clock = {}) {
  ProjectDatabaseOptions options;
  if (clock) options.withClock(std::move(clock));
  auto db = ProjectDatabase::open(path, options);
  EXPECT_TRUE(db.isOk()) << db.message();
  return std::make_shared<ProjectDatabase>(std::move(db).value());
}

std::optional<ScanLock> holderOf(const std::string& path, const std::string& scan) {
  auto db = ProjectDatabase::open(path);
  EXPECT_TRUE(db.isOk()) << db.message();
  auto holder = scanLockHolder(*db, scan);
  EXPECT_TRUE(holder.isOk()) << holder.message();
  return holder.isOk() ? *holder : std::nullopt;
}

// Another annotator on another host: its pid is never checked, only its heartbeat.
UserIdentity bobElsewhere() { return {"bob", "host-b", 4242}; }

// One project database, this process's locks (rita) and bob's from another host, on a clock the
// test moves.
class HeldScanLocksTest : public ::testing::Test {
 protected:
  test::TempDir dir;
  const std::string path = dir.file("lps-project.sqlite");
  std::shared_ptr<int64_t> now = std::make_shared<int64_t>(1'700'000'000'000);
  const WorkflowClock clock = [now = now] { return *now; };
  HeldScanLocks bob{openShared(path, clock), bobElsewhere()};
  HeldScanLocks mine{openShared(path, clock), currentIdentity("rita")};
};

TEST_F(HeldScanLocksTest, TwoHoldersOfOneProcessShareOneRowReleasedWithTheLast) {
  auto main_window = mine.acquire("00/000001");
  ASSERT_TRUE(main_window.isOk()) << main_window.message();
  EXPECT_TRUE(main_window->acquired);
  auto aggregation = mine.acquire("00/000001");  // the same process again: no deadlock
  ASSERT_TRUE(aggregation.isOk());
  EXPECT_TRUE(aggregation->acquired);
  EXPECT_FALSE(aggregation->taken_over);
  EXPECT_EQ(mine.holds("00/000001"), 2);
  EXPECT_EQ(mine.heldScans(), (std::vector<std::string>{"00/000001"}));

  auto refused = bob.acquire("00/000001");
  ASSERT_TRUE(refused.isOk());
  EXPECT_FALSE(refused->acquired);
  EXPECT_EQ(refused->holder->owner.user, "rita");
  EXPECT_EQ(bob.holds("00/000001"), 0);

  // The first holder lets go: the row stays, with this process's pid.
  ASSERT_TRUE(mine.release("00/000001"));
  EXPECT_EQ(mine.holds("00/000001"), 1);
  ASSERT_TRUE(holderOf(path, "00/000001"));
  EXPECT_EQ(holderOf(path, "00/000001")->owner.pid, static_cast<int64_t>(::getpid()));
  EXPECT_TRUE(mine.heartbeat("00/000001"));
  EXPECT_FALSE(bob.acquire("00/000001")->acquired);

  // The last one: the row goes and bob gets the scan.
  ASSERT_TRUE(mine.release("00/000001"));
  EXPECT_EQ(mine.holds("00/000001"), 0);
  EXPECT_FALSE(holderOf(path, "00/000001"));
  EXPECT_TRUE(bob.acquire("00/000001")->acquired);
  // A release of a scan this process does not hold leaves bob's row alone.
  ASSERT_TRUE(mine.release("00/000001"));
  EXPECT_EQ(holderOf(path, "00/000001")->owner.user, "bob");
}

TEST_F(HeldScanLocksTest, ALockTakenOverIsNotCountedAndTheOldHoldersReleaseKeepsTheNewRow) {
  ASSERT_TRUE(bob.acquire("00/000003")->acquired);
  *now += kDefaultStaleLockMs + 1000;  // bob's drive went away: silent past the timeout
  auto taken = mine.acquire("00/000003");
  ASSERT_TRUE(taken.isOk());
  ASSERT_TRUE(taken->acquired);
  ASSERT_TRUE(taken->taken_over);
  EXPECT_EQ(taken->takeover_reason, "silent for 61 s");

  // bob's process comes back: its heartbeat says so, a new acquire is refused and not counted.
  const Status beat = bob.heartbeat("00/000003");
  ASSERT_FALSE(beat);
  EXPECT_NE(beat.message().find("the lock is no longer yours"), std::string::npos);
  EXPECT_FALSE(bob.acquire("00/000003")->acquired);
  EXPECT_EQ(bob.holds("00/000003"), 1);  // its old hold, until it lets go
  ASSERT_TRUE(bob.release("00/000003"));
  EXPECT_EQ(bob.holds("00/000003"), 0);
  EXPECT_EQ(holderOf(path, "00/000003")->owner.user, "rita");
}

// liveHolder says what acquire would, and writes nothing: bob alive blocks, bob released or
// silent past the timeout does not, and neither does this process's own row.
TEST_F(HeldScanLocksTest, TheLiveHolderIsWhoWouldRefuseTheLockNow) {
  const auto live = [this](const std::string& scan) {
    auto holder = mine.liveHolder(scan);
    EXPECT_TRUE(holder.isOk()) << holder.message();
    return holder.isOk() ? *holder : std::nullopt;
  };

  EXPECT_FALSE(live("00/000001")) << "nobody holds it";
  ASSERT_TRUE(bob.acquire("00/000001")->acquired);
  ASSERT_TRUE(live("00/000001"));
  EXPECT_EQ(live("00/000001")->owner.user, "bob");
  EXPECT_FALSE(mine.acquire("00/000001")->acquired);

  // Silent exactly the timeout: still bob's; one millisecond more: free, and acquire agrees.
  *now += kDefaultStaleLockMs;
  EXPECT_TRUE(live("00/000001"));
  EXPECT_FALSE(mine.acquire("00/000001")->acquired);
  *now += 1;
  EXPECT_FALSE(live("00/000001"));
  EXPECT_EQ(holderOf(path, "00/000001")->owner.user, "bob") << "asking wrote nothing";
  EXPECT_TRUE(mine.acquire("00/000001")->acquired);
  EXPECT_FALSE(live("00/000001")) << "its own row";

  // Released: free.
  ASSERT_TRUE(bob.acquire("00/000002")->acquired);
  EXPECT_TRUE(live("00/000002"));
  ASSERT_TRUE(bob.release("00/000002"));
  EXPECT_FALSE(live("00/000002"));
}

}  // namespace
}  // namespace lps

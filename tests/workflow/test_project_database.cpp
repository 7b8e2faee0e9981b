// The project database (model/workflow/ProjectDatabase): review state, permissions, comments
// with selections and cameras, time, history, and the files it must refuse with a clear message:
// missing, locked, damaged, of a newer schema. Kill -9 during a write: tests/workflow/
// test_database_processes.cpp.

#include <gtest/gtest.h>

#include <fstream>

#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/ProjectSchema.h"
#include "model/workflow/ReviewQueue.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

struct FakeClock {
  std::shared_ptr<int64_t> now = std::make_shared<int64_t>(1'700'000'000'000);
  WorkflowClock clock() const {
    auto n = now;
    return [n] { return *n; };
  }
};

ProjectDatabase openOrDie(const std::string& path, ProjectDatabaseOptions options = {}) {
  auto db = ProjectDatabase::open(path, std::move(options));
  EXPECT_TRUE(db.isOk()) << db.message();
  return std::move(db).value();
}

int64_t queryInt(const std::string& path, const std::string& sql) {
  auto c = SqliteConnection::open(path, false, 1000);
  EXPECT_TRUE(c.isOk()) << c.message();
  auto v = c->queryInt(sql, "test");
  EXPECT_TRUE(v.isOk()) << v.message();
  return v.isOk() ? *v : -1;
}

TEST(ProjectDatabase, NewFileIsWalWithNewestSchemaAndEveryScanToDo) {
  test::TempDir dir;
  const std::string path = ProjectDatabase::defaultPath(dir.path());
  EXPECT_EQ(path, dir.file("lps-project.sqlite"));
  {
    ProjectDatabase db = openOrDie(path);
    auto r = db.review("00/000042");
    ASSERT_TRUE(r.isOk()) << r.message();
    EXPECT_EQ(r->state, ReviewState::kToDo);
    EXPECT_FALSE(r->assignee);
    EXPECT_TRUE(db.reviews()->empty());
  }
  EXPECT_EQ(queryInt(path, "PRAGMA user_version"), ProjectDatabase::kSchemaVersion);
  EXPECT_EQ(queryInt(path, "SELECT COUNT(*) FROM sqlite_master WHERE name = 'locks'"), 1);
  auto c = SqliteConnection::open(path, false, 1000);
  auto mode = c->prepare("PRAGMA journal_mode");
  ASSERT_TRUE(mode->step("mode").value());
  EXPECT_EQ(mode->text(0), "wal");
}

TEST(ProjectDatabase, StatesAssigneesCommentsTimeAndHistoryRoundTrip) {
  test::TempDir dir;
  FakeClock clock;
  const std::string path = dir.file("p.sqlite");
  {
    ProjectDatabase db = openOrDie(path, ProjectDatabaseOptions().withClock(clock.clock()));
    ASSERT_TRUE(db.setAssignee("00/000001", std::string("alice"), "lead"));
    ASSERT_TRUE(db.setReviewer("00/000001", std::string("rita"), "lead"));
    *clock.now += 1000;
    ASSERT_TRUE(
        db.setState("00/000001", ReviewState::kInProgress, "alice", ProjectRole::kAnnotator));
    ASSERT_TRUE(db.addTimeSpent("00/000001", "alice", 30.5));
    ASSERT_TRUE(db.addTimeSpent("00/000001", "alice", 12.0));
    ASSERT_TRUE(db.setState("00/000001", ReviewState::kInReview, "alice", ProjectRole::kAnnotator));
    *clock.now += 1000;
    ScanComment c;
    c.scan = "00/000001";
    c.author = "rita";
    c.text = "the car at the left is a truck";
    c.points = {3, 17, 4000000000u};
    c.camera = CameraPose{{1.5, -2.25, 30.0}, {0.1, 0.2, 0.3}, {0.0, 1.0, 0.0}};
    auto id = db.addComment(c);
    ASSERT_TRUE(id.isOk()) << id.message();
    ASSERT_TRUE(db.setState("00/000001", ReviewState::kRejected, "rita", ProjectRole::kReviewer,
                            "see the selection"));
    ASSERT_TRUE(db.setState("00/000002", ReviewState::kLabelled, "bob", ProjectRole::kAnnotator));
    ASSERT_TRUE(db.setState("00/000002", ReviewState::kRejected, "rita", ProjectRole::kReviewer, "",
                            {5, 6}, CameraPose{{4.0, 5.0, 6.0}, {0.0, 0.0, 0.5}, {0.0, 0.0, 1.0}}));
  }
  // A second connection (as another process would) reads what the first committed.
  ProjectDatabase db = openOrDie(path);
  auto all = db.reviews();
  ASSERT_TRUE(all.isOk());
  ASSERT_EQ(all->size(), 2u);
  const ScanReview& r = (*all)[0];
  EXPECT_EQ(r.scan, "00/000001");
  EXPECT_EQ(r.state, ReviewState::kRejected);
  EXPECT_EQ(r.assignee, std::optional<std::string>("alice"));
  EXPECT_EQ(r.reviewer, std::optional<std::string>("rita"));
  EXPECT_DOUBLE_EQ(r.seconds_spent, 42.5);
  EXPECT_EQ(r.updated_ms, 1'700'000'002'000);
  EXPECT_EQ((*all)[1].state, ReviewState::kRejected);
  ASSERT_EQ(db.comments("00/000002")->size(), 1u);
  EXPECT_EQ(db.comments("00/000002")->front().points, (std::vector<uint32_t>{5, 6}));
  EXPECT_EQ(db.comments("00/000002")->front().text, "");
  // The rejection's camera travels with its comment in the same transaction.
  ASSERT_TRUE(db.comments("00/000002")->front().camera);
  EXPECT_EQ(db.comments("00/000002")->front().camera->position,
            (std::array<double, 3>{4.0, 5.0, 6.0}));
  EXPECT_EQ(db.comments("00/000002")->front().camera->view_up,
            (std::array<double, 3>{0.0, 0.0, 1.0}));
  EXPECT_FALSE((*all)[1].assignee);

  auto comments = db.comments("00/000001");
  ASSERT_TRUE(comments.isOk());
  ASSERT_EQ(comments->size(), 2u);
  EXPECT_EQ((*comments)[0].text, "the car at the left is a truck");
  EXPECT_EQ((*comments)[0].points, (std::vector<uint32_t>{3, 17, 4000000000u}));
  ASSERT_TRUE((*comments)[0].camera);
  EXPECT_EQ((*comments)[0].camera->position, (std::array<double, 3>{1.5, -2.25, 30.0}));
  EXPECT_EQ((*comments)[0].camera->focal_point, (std::array<double, 3>{0.1, 0.2, 0.3}));
  EXPECT_EQ((*comments)[0].camera->view_up, (std::array<double, 3>{0.0, 1.0, 0.0}));
  EXPECT_EQ((*comments)[0].created_ms, 1'700'000'002'000);
  EXPECT_EQ((*comments)[1].text, "see the selection");
  EXPECT_TRUE((*comments)[1].points.empty());
  EXPECT_FALSE((*comments)[1].camera);

  auto events = db.events("00/000001");
  ASSERT_TRUE(events.isOk());
  std::vector<std::string> actions;
  for (const auto& e : *events) actions.push_back(e.action + ":" + e.user + ":" + e.detail);
  EXPECT_EQ(actions,
            (std::vector<std::string>{
                "assignee:lead:alice", "reviewer:lead:rita", "state:alice:todo -> in_progress",
                "time:alice:30.5 s", "time:alice:12 s", "state:alice:in_progress -> in_review",
                "comment:rita:the car at the left is a truck", "state:rita:in_review -> rejected",
                "comment:rita:see the selection"}));
  EXPECT_EQ(events->front().at_ms, 1'700'000'000'000);
  EXPECT_EQ(db.events()->size(), events->size() + 3);  // 00/000002: two states, a comment
}

TEST(ProjectDatabase, OnlyReviewersApproveAndOnlyTheAssignedReviewer) {
  test::TempDir dir;
  ProjectDatabase db = openOrDie(dir.file("p.sqlite"));
  const std::string scan = "01/000007";
  auto s = db.setState(scan, ReviewState::kApproved, "alice", ProjectRole::kAnnotator);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("only a reviewer may set approved"), std::string::npos) << s.message();
  EXPECT_FALSE(db.setState(scan, ReviewState::kRejected, "alice", ProjectRole::kAnnotator));
  ASSERT_TRUE(db.setReviewer(scan, std::string("rita"), "lead"));
  s = db.setState(scan, ReviewState::kApproved, "victor", ProjectRole::kReviewer);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("its reviewer is rita"), std::string::npos) << s.message();
  ASSERT_TRUE(db.setState(scan, ReviewState::kApproved, "rita", ProjectRole::kReviewer));
  // Approved is frozen for annotators; a reviewer may reopen it.
  s = db.setState(scan, ReviewState::kInProgress, "alice", ProjectRole::kAnnotator);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("approved"), std::string::npos);
  EXPECT_EQ(db.review(scan)->state, ReviewState::kApproved);
  EXPECT_TRUE(db.setState(scan, ReviewState::kInReview, "rita", ProjectRole::kReviewer));
  // Refused changes left no events behind: reviewer, approved, in_review.
  EXPECT_EQ(db.events(scan)->size(), 3u);
}

TEST(ProjectDatabase, PermissionTableMatchesTheReadme) {
  for (ReviewState from : allReviewStates()) {
    for (ReviewState to : allReviewStates()) {
      EXPECT_TRUE(checkTransition(ProjectRole::kReviewer, from, to));
      const bool annotator_may = from != ReviewState::kApproved && to != ReviewState::kApproved &&
                                 to != ReviewState::kRejected;
      EXPECT_EQ(checkTransition(ProjectRole::kAnnotator, from, to).isOk(), annotator_may)
          << reviewStateName(from) << " -> " << reviewStateName(to);
    }
    EXPECT_EQ(reviewStateFromName(reviewStateName(from)), from);
  }
  EXPECT_FALSE(reviewStateFromName("done"));
}

TEST(ProjectDatabase, MissingFileIsAnErrorWhenNotCreating) {
  test::TempDir dir;
  auto db = ProjectDatabase::open(dir.file("absent.sqlite"),
                                  ProjectDatabaseOptions().createIfMissing(false));
  ASSERT_FALSE(db);
  EXPECT_NE(db.message().find("no project database here"), std::string::npos) << db.message();
  EXPECT_FALSE(std::filesystem::exists(dir.file("absent.sqlite")));
}

TEST(ProjectDatabase, FileThatIsNotSqliteIsRefusedAndLeftAlone) {
  test::TempDir dir;
  const std::string path = dir.file("p.sqlite");
  const std::string garbage(5000, 'g');
  std::ofstream(path, std::ios::binary) << garbage;
  auto db = ProjectDatabase::open(path);
  ASSERT_FALSE(db);
  EXPECT_NE(db.message().find("not a project database"), std::string::npos) << db.message();
  std::ifstream in(path, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), garbage);
}

TEST(ProjectDatabase, DamagedPagesAreRefused) {
  test::TempDir dir;
  const std::string path = dir.file("p.sqlite");
  {
    ProjectDatabase db = openOrDie(path);
    for (int i = 0; i < 200; ++i) {
      ASSERT_TRUE(db.addComment({0, "00/000001", "a", std::string(300, 'c'), 0, {}, {}}));
    }
    // Fold the WAL into the main file so the damage below hits committed pages.
    ASSERT_TRUE(db.connection().exec("PRAGMA wal_checkpoint(TRUNCATE)", "checkpoint"));
  }
  {
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    // The header of the fourth page (a b-tree page: its type byte becomes invalid).
    f.seekp(4096 * 3);
    const std::string noise(64, '\xA5');
    f.write(noise.data(), noise.size());
  }
  auto db = ProjectDatabase::open(path);
  ASSERT_FALSE(db);
  EXPECT_TRUE(db.message().find("damaged") != std::string::npos ||
              db.message().find("not a project database") != std::string::npos)
      << db.message();
}

TEST(ProjectDatabase, NewerSchemaIsRefusedUntouched) {
  test::TempDir dir;
  const std::string path = dir.file("p.sqlite");
  { openOrDie(path); }
  {
    auto c = SqliteConnection::open(path, false, 1000);
    ASSERT_TRUE(c->exec("PRAGMA user_version = 99", "test"));
  }
  auto db = ProjectDatabase::open(path);
  ASSERT_FALSE(db);
  EXPECT_NE(db.message().find("schema version 99, newer than this LPS Studio reads (2)"),
            std::string::npos)
      << db.message();
  EXPECT_EQ(queryInt(path, "PRAGMA user_version"), 99);
}

TEST(ProjectDatabase, WriteWhileAnotherConnectionHoldsTheWriteLockFailsClearly) {
  test::TempDir dir;
  const std::string path = dir.file("p.sqlite");
  ProjectDatabase db = openOrDie(path, ProjectDatabaseOptions().busyTimeoutMs(50));
  auto other = SqliteConnection::open(path, false, 50);
  ASSERT_TRUE(other->exec("BEGIN IMMEDIATE", "test"));
  auto s = db.setState("00/000001", ReviewState::kInProgress, "alice", ProjectRole::kAnnotator);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("database is locked"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("another process is writing"), std::string::npos) << s.message();
  // Reads still work under WAL while the other writer holds its lock.
  EXPECT_TRUE(db.review("00/000001").isOk());
  ASSERT_TRUE(other->exec("ROLLBACK", "test"));
  EXPECT_TRUE(db.setState("00/000001", ReviewState::kInProgress, "alice", ProjectRole::kAnnotator));
}

TEST(ProjectDatabase, VersionOneFileIsMigratedKeepingItsRows) {
  test::TempDir dir;
  const std::string path = dir.file("v1.sqlite");
  {
    // Written by hand as schema 1 was released: no locks table.
    auto c = SqliteConnection::open(path, true, 1000);
    ASSERT_TRUE(c->exec(projectSchemaMigrations()[0], "v1"));
    ASSERT_TRUE(
        c->exec("INSERT INTO scans(scan, state, assignee) VALUES ('02/000003', "
                "'labelled', 'bob'); PRAGMA user_version = 1",
                "v1"));
  }
  ProjectDatabase db = openOrDie(path);
  EXPECT_EQ(queryInt(path, "PRAGMA user_version"), 2);
  EXPECT_EQ(queryInt(path, "SELECT COUNT(*) FROM sqlite_master WHERE name = 'locks'"), 1);
  auto r = db.review("02/000003");
  EXPECT_EQ(r->state, ReviewState::kLabelled);
  EXPECT_EQ(r->assignee, std::optional<std::string>("bob"));
}

}  // namespace
}  // namespace lps

namespace lps {
namespace {

TEST(ReviewQueue, NextScanWrapsAroundAndVisitsTheCurrentOneLast) {
  using S = ReviewState;
  const std::vector<S> states = {S::kApproved, S::kRejected, S::kInReview, S::kLabelled,
                                 S::kToDo,     S::kInReview, S::kApproved};
  EXPECT_EQ(nextScanNeeding(states, 1, ReviewWork::kToDo), 4u);
  EXPECT_EQ(nextScanNeeding(states, 4, ReviewWork::kToDo), 1u);  // wraps past the end
  EXPECT_EQ(nextScanNeeding(states, 2, ReviewWork::kToReview), 5u);
  EXPECT_EQ(nextScanNeeding(states, 5, ReviewWork::kToReview), 2u);
  EXPECT_EQ(nextScanNeeding(states, states.size(), ReviewWork::kToReview), 2u);  // none open
  EXPECT_EQ(nextScanNeeding({S::kInReview}, 0, ReviewWork::kToReview), 0u);      // only itself
  EXPECT_FALSE(nextScanNeeding({S::kApproved, S::kLabelled}, 0, ReviewWork::kToDo));
  EXPECT_FALSE(nextScanNeeding({}, 0, ReviewWork::kToDo));
}

}  // namespace
}  // namespace lps

// `lps status` end to end: the built binary on a hand-made dataset and its project database.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/ScanLocks.h"
#include "model/workflow/UserIdentity.h"
#include "tests/support/RunCommand.h"
#include "tests/workflow/DatasetFiles.h"

namespace lps {
namespace {

test::CommandResult runStatus(const std::string& args) {
  return test::runCommand("LPS_USER=tester '" + test::lpsBinary() + "' status " + args);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Two sequences: 00 with three scans, 01 with one.
void writeDataset(const std::string& root) {
  test::writeSequence(root, "00",
                      {{test::cleanScene()}, {test::cleanScene()}, {test::cleanScene()}});
  test::writeSequence(root, "01", {{test::cleanScene()}});
}

TEST(StatusCli, WithoutDatabaseEveryScanIsToDoAndNothingIsCreated) {
  test::TempDir dir;
  writeDataset(dir.path());
  const auto r = runStatus("'" + dir.path() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("no project database yet"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["scans"].size(), 4u);
  EXPECT_EQ(j["scans"][0]["scan"], "00/000000");
  EXPECT_EQ(j["scans"][3]["scan"], "01/000000");
  for (const auto& s : j["scans"]) {
    EXPECT_EQ(s["status"], "todo");
    EXPECT_TRUE(s["assignee"].is_null());
    EXPECT_TRUE(s["comments"].empty());
  }
  EXPECT_EQ(j["sequences"]["00"]["todo"], 3);
  EXPECT_EQ(j["sequences"]["01"]["scans"], 1);
  EXPECT_FALSE(std::filesystem::exists(dir.file("lps-project.sqlite")));
}

TEST(StatusCli, SetAssignReviewAndReportPerSequenceAndPerson) {
  test::TempDir dir;
  writeDataset(dir.path());
  const std::string d = "'" + dir.path() + "'";
  ASSERT_EQ(runStatus(d + " --assign 00/000000 alice").exit_code, 0);
  ASSERT_EQ(runStatus(d + " --assign 00/000001 alice").exit_code, 0);
  ASSERT_EQ(runStatus(d + " --assign 01/000000 bob --review-by 01/000000 rita").exit_code, 0);
  auto r = runStatus(d + " --set 00/000000 in_review --user alice");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("00/000000: todo -> in_review (alice)"), std::string::npos) << r.err;
  // An annotator may not approve; the database is unchanged by the refusal.
  r = runStatus(d + " --set 00/000000 approved --user alice");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("only a reviewer may set approved"), std::string::npos) << r.err;
  r = runStatus(d + " --set 00/000000 approved --role reviewer --comment 'clean, thanks'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 01/000000 has a named reviewer: only rita rejects it.
  EXPECT_EQ(runStatus(d + " --set 01/000000 rejected --role reviewer").exit_code, 2);
  ASSERT_EQ(runStatus(d + " --set 01/000000 rejected --role reviewer --user rita --comment "
                          "'pole is vegetation'")
                .exit_code,
            0);

  r = runStatus(d + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["database"], dir.file("lps-project.sqlite"));
  ASSERT_EQ(j["scans"].size(), 4u);
  const auto& first = j["scans"][0];
  EXPECT_EQ(first["scan"], "00/000000");
  EXPECT_EQ(first["status"], "approved");
  EXPECT_EQ(first["assignee"], "alice");
  EXPECT_TRUE(first["reviewer"].is_null());
  ASSERT_EQ(first["comments"].size(), 1u);
  EXPECT_EQ(first["comments"][0]["text"], "clean, thanks");
  EXPECT_EQ(first["comments"][0]["author"], "tester");
  EXPECT_TRUE(first["comments"][0]["camera"].is_null());
  EXPECT_EQ(j["scans"][1]["status"], "todo");
  EXPECT_EQ(j["scans"][3]["status"], "rejected");
  EXPECT_EQ(j["scans"][3]["reviewer"], "rita");
  EXPECT_EQ(j["scans"][3]["comments"][0]["author"], "rita");
  EXPECT_EQ(j["sequences"]["00"]["approved"], 1);
  EXPECT_EQ(j["sequences"]["00"]["todo"], 2);
  EXPECT_EQ(j["sequences"]["01"]["rejected"], 1);
  EXPECT_EQ(j["people"]["alice"]["assigned"], 2);
  EXPECT_EQ(j["people"]["alice"]["approved"], 1);
  EXPECT_EQ(j["people"]["bob"]["rejected"], 1);
  EXPECT_FALSE(j["people"].contains("rita"));

  r = runStatus(d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sequence 00  3 scans  todo 2  approved 1  (33% approved)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("sequence 01  1 scans  rejected 1  (0% approved)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("person alice  2 scans  todo 1  approved 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("person (unassigned)  1 scans  todo 1"), std::string::npos) << r.out;
}

// Another annotator's studio holds 00/000001: status names the holder; --unlock refuses a live
// lock and clears it once it counts as stale, through the same takeover a second studio makes.
TEST(StatusCli, LocksAreListedAndOnlyAStaleOneIsCleared) {
  test::TempDir dir;
  writeDataset(dir.path());
  const std::string d = "'" + dir.path() + "'";
  const UserIdentity alice{"alice", "other-host", 4242};
  {
    auto db = ProjectDatabase::open(dir.file("lps-project.sqlite"));
    ASSERT_TRUE(db.isOk()) << db.message();
    auto lock = acquireScanLock(*db, "00/000001", alice);
    ASSERT_TRUE(lock.isOk() && lock->acquired);
  }
  auto r = runStatus(d + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["scans"][0]["lock"].is_null());
  const auto& lock = j["scans"][1]["lock"];
  ASSERT_TRUE(lock.is_object()) << j["scans"][1].dump();
  EXPECT_EQ(lock["user"], "alice");
  EXPECT_EQ(lock["host"], "other-host");
  EXPECT_EQ(lock["pid"], 4242);
  EXPECT_EQ(lock["stale"], false);
  EXPECT_GE(lock["silent_s"].get<double>(), 0.0);

  r = runStatus(d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("locked 00/000001 by alice on other-host (pid 4242)"), std::string::npos)
      << r.out;

  r = runStatus(d + " --unlock 00/000001");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("00/000001 is locked by alice on other-host (pid 4242)"), std::string::npos)
      << r.err;
  EXPECT_EQ(runStatus(d + " --unlock 07/000001").exit_code, 2);  // no such scan

  // With a stale timeout of 0 s the lock is already stale.
  r = runStatus(d + " --unlock 00/000001 --stale-after 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("cleared the lock of alice on other-host (pid 4242)"), std::string::npos)
      << r.err;
  j = nlohmann::json::parse(runStatus(d + " --json").out);
  EXPECT_TRUE(j["scans"][1]["lock"].is_null());
  r = runStatus(d + " --unlock 00/000001");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("00/000001: was not locked"), std::string::npos) << r.err;
}

// A lock whose process on this host has ended is stale at once, as the studio would see it.
TEST(StatusCli, ALockOfAnEndedLocalProcessIsStale) {
  test::TempDir dir;
  writeDataset(dir.path());
  // The pid of a child that has exited and been reaped.
  const pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);
  UserIdentity gone = currentIdentity("bob");
  gone.pid = child;
  ASSERT_FALSE(processIsRunning(gone.pid));
  {
    auto db = ProjectDatabase::open(dir.file("lps-project.sqlite"));
    ASSERT_TRUE(db.isOk()) << db.message();
    ASSERT_TRUE(acquireScanLock(*db, "01/000000", gone)->acquired);
  }
  const auto r = runStatus("'" + dir.path() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["scans"][3]["lock"]["user"], "bob");
  EXPECT_EQ(j["scans"][3]["lock"]["stale"], true);
}

TEST(StatusCli, OtherDatabasePathAndBadArguments) {
  test::TempDir dir;
  writeDataset(dir.path());
  const std::string d = "'" + dir.path() + "'";
  const std::string db = dir.file("elsewhere.sqlite");
  ASSERT_EQ(runStatus(d + " --db '" + db + "' --set 00/000002 labelled").exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(db));
  EXPECT_FALSE(std::filesystem::exists(dir.file("lps-project.sqlite")));
  auto j = nlohmann::json::parse(runStatus(d + " --db '" + db + "' --json").out);
  EXPECT_EQ(j["scans"][2]["status"], "labelled");

  auto r = runStatus(d + " --set 00/000099 labelled");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("00/000099: no such scan"), std::string::npos) << r.err;
  r = runStatus(d + " --set 00/000001 done");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'done' is not a state"), std::string::npos) << r.err;
  r = runStatus(d + " --comment 'lonely'");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(StatusCli, DamagedOrNewerDatabaseIsReportedAndLabelsAreUntouched) {
  test::TempDir dir;
  writeDataset(dir.path());
  const std::string d = "'" + dir.path() + "'";
  const std::string label = dir.path() + "/sequences/00/labels/000000.label";
  const std::string labels_before = slurp(label);
  const std::string db = dir.file("lps-project.sqlite");
  std::ofstream(db, std::ios::binary) << std::string(4096, 'z');
  for (const std::string args : {" --json", " --set 00/000000 labelled"}) {
    const auto r = runStatus(d + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find("not a project database"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("the label files are not affected"), std::string::npos) << r.err;
  }
  EXPECT_EQ(slurp(label), labels_before);
  EXPECT_EQ(slurp(db), std::string(4096, 'z'));
}

}  // namespace
}  // namespace lps

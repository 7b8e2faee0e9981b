// app/scripts/adapt.sh end to end at a tiny scale: a tiny network, a few steps, three simulated
// scans and two real scans from other drives; then a rerun that keeps every finished stage, a
// resume from a checkpoint, and the refusals of validation scans in the unlabelled input.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/RunCommand.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"
#include "tests/support/TinyArchitecture.h"

namespace lps::test {
namespace {
namespace fs = std::filesystem;

const char* kRealA = "kitti_raw/kitti_object/training/velodyne/000000.bin";
const char* kRealB = "kitti_raw/kitti_object/training/velodyne/000001.bin";

class AdaptScript : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!haveSharedData() || !fs::exists(sharedData(kRealA))) {
      GTEST_SKIP() << "shared test data not found at " << sharedData();
    }
    std::ofstream(dir_.file("tiny.json")) << tinyArchitecture().toJson();
    const auto sim = runCommand(lpsBinary() + " simulate --out " + dir_.file("sim") +
                                " --sequences 00 --scans 3 --seed 1");
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
  }

  // The script with the tiny settings, on the given --real arguments.
  CommandResult adapt(const std::string& real_args) {
    return runCommand(
        sourcePath("app/scripts/adapt.sh") + " --lps " + lpsBinary() + " --sim " +
        dir_.file("sim") + " " + real_args + " --work " + dir_.file("work") + " --held-out " +
        sharedData("semantickitti") + " --architecture " + dir_.file("tiny.json") +
        " --train-sequences 00 --rounds 2 --teacher-iterations 3 --student-iterations 3"
        " --batch 2"
        " --warmup 0 --lr 0.01 --mix-probability 1 --remission-dropout 0.5 --ground-consistent"
        " -- --log-every 1 --no-augment");
  }

  std::string work(const std::string& relative) const { return dir_.file("work/" + relative); }
  TempDir dir_;
};

int logRows(const std::string& csv) {
  std::ifstream in(csv);
  std::string line;
  int rows = -1;  // header
  while (std::getline(in, line)) rows += !line.empty();
  return rows;
}

TEST_F(AdaptScript, RunsEveryRoundThenKeepsFinishedStagesAndResumesTraining) {
  const std::string real = " --real " + sharedData(kRealA) + " --real " + sharedData(kRealB);
  const auto first = adapt(real);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  // The real set is exactly the two scans given, in order.
  EXPECT_EQ(readWholeFileForTest(work("real/sources.txt")),
            fs::canonical(sharedData(kRealA)).string() + "\n" +
                fs::canonical(sharedData(kRealB)).string() + "\n");
  for (int round : {1, 2}) {
    const std::string r = "round-" + std::to_string(round);
    std::ifstream manifest(work(r + "/pseudo/manifest.json"));
    ASSERT_TRUE(manifest) << r;
    const auto m = nlohmann::json::parse(manifest);
    EXPECT_EQ(m["counts"]["scans"], 2) << m.dump();
    EXPECT_EQ(m["ground_consistent"], true) << m.dump();  // --ground-consistent passed on
    EXPECT_EQ(logRows(work(r + "/student.h5.log.csv")), 3) << r;
    EXPECT_TRUE(fs::exists(work(r + "/heldout-eval.txt"))) << r;
    EXPECT_TRUE(fs::exists(work(r + "/heldout-xyz-eval.txt"))) << r;
  }
  // Each round's teacher is the previous round's student.
  for (int round : {1, 2}) {
    std::ifstream in(work("round-" + std::to_string(round) + "/pseudo/manifest.json"));
    EXPECT_EQ(nlohmann::json::parse(in)["model"],
              work("round-" + std::to_string(round - 1) + "/student.h5"));
  }
  EXPECT_EQ(fs::canonical(work("final.h5")), fs::canonical(work("round-2/student.h5")));
  EXPECT_NE(first.out.find("== round 2"), std::string::npos) << first.out;

  // Rerun: nothing is trained again.
  const auto model_time = fs::last_write_time(work("round-2/student.h5"));
  const auto again = adapt(real);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("kept " + work("round-2/student.h5")), std::string::npos) << again.err;
  EXPECT_EQ(fs::last_write_time(work("round-2/student.h5")), model_time);

  // An interrupted student (no .done, a checkpoint) resumes instead of starting over.
  fs::remove(work("round-2/student.h5.done"));
  const auto resumed = adapt(real);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resuming " + work("round-2/student.h5")), std::string::npos);
  EXPECT_EQ(logRows(work("round-2/student.h5.log.csv")), 3);

  // Other real scans in the same work folder are refused.
  const auto other = adapt(" --real " + sharedData(kRealA));
  EXPECT_NE(other.exit_code, 0);
  EXPECT_NE(other.err.find("other real scans"), std::string::npos) << other.err;
}

TEST_F(AdaptScript, RefusesValidationScansInTheUnlabelledInput) {
  // Frame 0 of the run is the labelled validation scan 00/000000, stored as an x y z PCD: a copy
  // outside the data folder is still recognised by its points, before anything is trained.
  fs::create_directories(dir_.file("real"));
  fs::copy_file(sharedData("semantickitti_seq00_run/sequences/00/velodyne/000000.pcd"),
                dir_.file("real/frame.pcd"));
  fs::copy_file(sharedData(kRealA), dir_.file("real/other.bin"));
  const auto copied = adapt(" --real " + dir_.file("real"));
  EXPECT_EQ(copied.exit_code, 2) << copied.err;
  EXPECT_NE(copied.err.find("held out: " + dir_.file("work/real/sequences/00/velodyne/000000.pcd")),
            std::string::npos)
      << copied.err;
  EXPECT_NE(copied.err.find("semantickitti/sequences/00/velodyne/000000.bin"), std::string::npos);
  EXPECT_FALSE(fs::exists(work("round-0/student.h5")));

  // A path inside the held-out dataset is refused by its place alone.
  const auto inside =
      adapt(" --real " + sharedData("semantickitti/sequences/00/velodyne/000001.bin"));
  EXPECT_EQ(inside.exit_code, 2);
  EXPECT_NE(inside.err.find("lies in the held-out dataset"), std::string::npos) << inside.err;
  // So is a link to one in a folder of links.
  fs::create_directories(dir_.file("links"));
  fs::create_symlink(sharedData("semantickitti/sequences/00/velodyne/000002.bin"),
                     dir_.file("links/scan.bin"));
  const auto linked = adapt(" --real " + dir_.file("links"));
  EXPECT_EQ(linked.exit_code, 2);
  EXPECT_NE(linked.err.find("links/scan.bin lies in the held-out dataset"), std::string::npos)
      << linked.err;
}

}  // namespace
}  // namespace lps::test

// The training pipeline end to end through its facade, on tiny models.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "inference/EfficientLpsConfig.h"
#include "inference/TorchThreads.h"
#include "inference/Trainer.h"
#include "model/io/ResourcePaths.h"
#include "tests/support/RunCommand.h"
#include "tests/support/TestData.h"
#include "tests/support/TinyArchitecture.h"

namespace lps::inference {
namespace {
namespace fs = std::filesystem;

std::string tinyArchitecture() { return test::tinyArchitecture().toJson(); }

// DATASET/sequences/00 holding links to the real scan 000000 and its labels.
void linkRealScan(const std::string& root) {
  const fs::path seq = fs::path(root) / "sequences" / "00";
  fs::create_directories(seq / "velodyne");
  fs::create_directories(seq / "labels");
  fs::create_symlink(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"),
                     seq / "velodyne" / "000000.bin");
  fs::create_symlink(test::sharedData("semantickitti/sequences/00/labels/000000.label"),
                     seq / "labels" / "000000.label");
}

TrainingOptions tinyRun(const std::string& dataset, const std::string& out, int64_t iterations) {
  TrainingOptions o;
  o.architecture_json = tinyArchitecture();
  o.dataset = dataset;
  o.train_sequences = {"00"};
  o.out = out;
  o.iterations = iterations;
  o.threads = 1;
  o.batch_size = 1;
  o.learning_rate = 0.01;
  o.warmup_iterations = 0;
  o.lr_drops = {};
  o.augment = false;
  o.log_every = 1;
  o.checkpoint_every = 1000;
  return o;
}

LabelSchema schema() { return *LabelSchema::load(defaultSchemaPath()); }

TEST(Trainer, AFewStepsOnOneScanLowerTheLossAndEveryTermIsFinite) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  linkRealScan(dir.file("data"));
  std::vector<TrainingProgress> seen;
  auto report = train(tinyRun(dir.file("data"), dir.file("m.h5"), 12), schema(),
                      [&](const TrainingProgress& p) { seen.push_back(p); });
  ASSERT_TRUE(report) << report.message();
  ASSERT_EQ(seen.size(), 12u);
  for (const auto& p : seen) {
    for (const auto& [name, value] : p.losses) EXPECT_TRUE(std::isfinite(value)) << name;
  }
  std::set<std::string> names;
  for (const auto& [name, value] : seen[0].losses) names.insert(name);
  for (const char* term : {"semantic_log", "semantic_lovasz", "rpn_objectness", "rpn_box",
                           "roi_class", "roi_box", "mask", "refine", "total"}) {
    EXPECT_TRUE(names.count(term)) << term;
  }
  const double first = (seen[0].total_loss + seen[1].total_loss) / 2;
  const double last = (seen[10].total_loss + seen[11].total_loss) / 2;
  EXPECT_LT(last, first);
  EXPECT_TRUE(fs::exists(dir.file("m.h5")));
  EXPECT_TRUE(fs::exists(dir.file("m.h5.log.csv")));
  EXPECT_TRUE(fs::exists(dir.file("m.h5.loss.png")));
  EXPECT_TRUE(fs::exists(checkpointPathFor(dir.file("m.h5"))));
}

TEST(Trainer, AblationSwitchesRemoveTheirTerms) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  linkRealScan(dir.file("data"));
  auto o = tinyRun(dir.file("data"), dir.file("m.h5"), 1);
  o.instance_loss = false;
  o.refine_loss = false;
  std::vector<std::string> names;
  auto report = train(o, schema(), [&](const TrainingProgress& p) {
    for (const auto& kv : p.losses) names.push_back(kv.first);
  });
  ASSERT_TRUE(report) << report.message();
  EXPECT_EQ(names, (std::vector<std::string>{"semantic_log", "semantic_lovasz", "total"}));
}

TEST(Trainer, ResumeGivesTheSameLossesAsAnUninterruptedRun) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  linkRealScan(dir.file("data"));
  std::map<int64_t, double> straight, resumed;
  auto a = train(tinyRun(dir.file("data"), dir.file("a.h5"), 5), schema(),
                 [&](const TrainingProgress& p) { straight[p.step] = p.total_loss; });
  ASSERT_TRUE(a) << a.message();
  auto first = train(tinyRun(dir.file("data"), dir.file("b.h5"), 3), schema());
  ASSERT_TRUE(first) << first.message();
  auto o = tinyRun(dir.file("data"), dir.file("b.h5"), 5);
  o.resume = checkpointPathFor(dir.file("b.h5"));
  auto second =
      train(o, schema(), [&](const TrainingProgress& p) { resumed[p.step] = p.total_loss; });
  ASSERT_TRUE(second) << second.message();
  ASSERT_EQ(resumed.size(), 2u);
  EXPECT_DOUBLE_EQ(resumed[4], straight[4]);
  EXPECT_DOUBLE_EQ(resumed[5], straight[5]);
}

TEST(Trainer, BadInputIsReported) {
  test::TempDir dir;
  auto o = tinyRun(dir.file("absent"), dir.file("m.h5"), 1);
  auto r = train(o, schema());
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("absent"), std::string::npos);
  o.dataset = dir.path();
  o.resume = dir.file("missing.ckpt.h5");
  EXPECT_FALSE(train(o, schema()));
}

// The trainer asks for its threads through the process-wide setting (inference/TorchThreads.h)
// that prediction uses too, so both see the same count afterwards.
TEST(Trainer, RunsWithTheIntraOpThreadsItWasGiven) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  linkRealScan(dir.file("data"));
  useIntraOpThreads(1);
  TrainingOptions o = tinyRun(dir.file("data"), dir.file("m.h5"), 1);
  o.threads = 2;
  auto report = train(o, schema());
  ASSERT_TRUE(report) << report.message();
  EXPECT_EQ(intraOpThreads(), 2);
  useIntraOpThreads(1);
}

}  // namespace
}  // namespace lps::inference

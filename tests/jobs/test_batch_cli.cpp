// Sharded batch work end to end with the built `lps`: --shard covers every scan once and gives
// the bytes of one process, mpirun -np 2 gives the same predictions and `lps eval` figures, a
// killed job re-run completes the set, --force redoes, and eval tallies merge exactly; two scans
// in flight (--threads 2) write the bytes of one thread and stop at a bad scan where it would.
// A simulated dataset (lps simulate) and a tiny random-weight model keep it fast.

#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "inference/WeightsFile.h"
#include "model/io/LabelFile.h"
#include "model/io/ResourcePaths.h"
#include "model/io/SemanticKittiDataset.h"
#include "tests/jobs/BatchCliSupport.h"
#include "tests/support/TestData.h"
#include "tests/support/TinyArchitecture.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

using test::FileSet;
using test::filesUnder;
using test::lps;
using test::mpirun2;
using test::parseJson;

std::size_t labelFilesIn(const FileSet& files) { return test::filesEndingIn(files, ".label"); }

// One simulated dataset, a tiny model and its single-process predictions, for all tests.
class BatchCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>();
    ASSERT_TRUE(test::makeSimulatedDatasetAndTinyModel(dataset(), model()));
    const test::CommandResult single = lps(predictArgs(reference()));
    ASSERT_EQ(single.exit_code, 0) << single.err;
    reference_files_ = new FileSet(filesUnder(reference()));
  }
  static void TearDownTestSuite() {
    delete reference_files_;
    reference_files_ = nullptr;
    dir_.reset();
  }

  static std::string dataset() { return dir_->file("sim"); }
  static std::string model() { return dir_->file("tiny.h5"); }
  static std::string reference() { return dir_->file("reference"); }
  static std::string predictArgs(const std::string& out) {
    return "predict --model " + model() + " --dataset " + dataset() + " --out " + out;
  }
  static const FileSet& referenceFiles() { return *reference_files_; }
  static constexpr std::size_t kScans = 4;

  // Fresh output folder for one test.
  std::string out(const std::string& name) const { return dir_->file(name); }

  static std::unique_ptr<test::TempDir> dir_;
  static FileSet* reference_files_;
};

std::unique_ptr<test::TempDir> BatchCli::dir_;
FileSet* BatchCli::reference_files_ = nullptr;

TEST_F(BatchCli, ShardsCoverEveryScanOnceAndTogetherEqualOneProcess) {
  ASSERT_EQ(labelFilesIn(referenceFiles()), kScans);
  ASSERT_EQ(referenceFiles().size(), 2 * kScans);  // labels and confidence
  const test::CommandResult bad = lps(predictArgs(out("bad")) + " --shard 4/4");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("K/N"), std::string::npos) << bad.err;

  const std::string folder = out("shards");
  auto scans = SemanticKittiDataset::open(dataset());
  ASSERT_TRUE(scans);
  const std::vector<ScanEntry> list = scans->allScans();
  std::size_t before = 0;
  for (int k = 0; k < 3; ++k) {
    const nlohmann::json j =
        parseJson(lps(predictArgs(folder) + " --shard " + std::to_string(k) + "/3 --json"));
    const std::size_t expected = test::expectShardWroteItsScans(folder, list, k, 3, "predictions");
    EXPECT_EQ(j["scans"], expected);
    EXPECT_EQ(j["scans_skipped"], 0);
    const std::size_t now = labelFilesIn(filesUnder(folder));
    EXPECT_EQ(now, before + expected) << "shard " << k << " wrote scans of another shard";
    before = now;
  }
  EXPECT_EQ(filesUnder(folder), referenceFiles());
}

TEST_F(BatchCli, TwoThreadsGiveTheBytesOfOneInTheSameOrder) {
  // Two scans in flight (the default for --threads 2) and one scan with two operator threads
  // write what one thread writes, and the log names the scans in list order.
  for (const std::string& threads : {std::string("2"), std::string("2 --scans-in-flight 1")}) {
    const std::string folder = out(threads == "2" ? "two_in_flight" : "two_intra_op");
    const test::CommandResult r = lps(predictArgs(folder) + " --threads " + threads + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = parseJson(r);
    EXPECT_EQ(j["scans"], kScans);
    EXPECT_EQ(j["threads"], 2);
    EXPECT_EQ(j["scans_in_flight"], threads == "2" ? 2 : 1);
    EXPECT_EQ(j["intra_op_threads"], threads == "2" ? 1 : 2);
    EXPECT_GT(j["cpu_ms_per_scan"].get<double>(), 0.0);
    EXPECT_GT(j["scans_per_second"].get<double>(), 0.0);
    if (threads == "2") {
      EXPECT_EQ(filesUnder(folder), referenceFiles()) << "--threads " << threads;
    } else {
      // Two threads per operator may round the confidences differently; labels stay.
      const FileSet files = filesUnder(folder);
      ASSERT_EQ(files.size(), referenceFiles().size());
      for (const auto& [name, bytes] : files) {
        if (name.find("/predictions/") != std::string::npos) {
          EXPECT_EQ(bytes, referenceFiles().at(name)) << name;
        }
      }
    }
    std::size_t at = 0, logged = 0;
    for (const auto& [name, bytes] : referenceFiles()) {  // sorted: sequence, then frame
      const auto slash = name.find("/predictions/");
      if (slash == std::string::npos) continue;
      const std::string sequence = fs::path(name.substr(0, slash)).filename().string();
      const std::string frame = fs::path(name).stem().string();
      const auto found = r.err.find("predict " + sequence + "/" + frame + " ", at);
      ASSERT_NE(found, std::string::npos) << sequence << "/" << frame << " after offset " << at;
      at = found;
      ++logged;
    }
    EXPECT_EQ(logged, kScans);
  }
}

TEST_F(BatchCli, WithTwoScansInFlightABadScanStopsTheRunWhereOneThreadWould) {
  // The third scan of the list is truncated: the two before it are written as one thread writes
  // them, nothing after it, and the error names the file.
  const std::string data = out("broken_data");
  fs::copy(dataset(), data, fs::copy_options::recursive);
  auto opened = SemanticKittiDataset::open(data);
  ASSERT_TRUE(opened) << opened.message();
  const std::vector<ScanEntry> list = opened->allScans();
  ASSERT_EQ(list.size(), kScans);
  fs::resize_file(list[2].scan_path, 7);  // not a whole point
  const std::string folder = out("broken_pred");
  const test::CommandResult r = lps("predict --model " + model() + " --dataset " + data +
                                    " --out " + folder + " --threads 2");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(list[2].scan_path), std::string::npos) << r.err;
  const FileSet files = filesUnder(folder);
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string name =
        "sequences/" + list[k].sequence + "/predictions/" + list[k].frame + ".label";
    if (k < 2) {
      ASSERT_EQ(files.count(name), 1u) << name;
      EXPECT_EQ(files.at(name), referenceFiles().at(name)) << name;
    } else {
      EXPECT_EQ(files.count(name), 0u) << name;
    }
  }
}

TEST_F(BatchCli, KilledJobRerunCompletesTheSetWithoutTruncatedFiles) {
  const std::string folder = out("killed");
  // SIGKILL as soon as the first label file appears.
  ASSERT_TRUE(test::killWhen(
      {test::lpsBinary(), "predict", "--model", model(), "--dataset", dataset(), "--out", folder},
      [&] { return labelFilesIn(filesUnder(folder)) > 0; }))
      << "the job ended before it was killed";

  const FileSet partial = filesUnder(folder);
  const std::size_t done = labelFilesIn(partial);
  ASSERT_GE(done, 1u);
  ASSERT_LT(done, kScans) << "killed too late to test a resume";
  // Whatever is there is whole: the bytes of the complete run.
  for (const auto& [path, bytes] : partial) {
    ASSERT_TRUE(referenceFiles().count(path)) << path;
    EXPECT_EQ(bytes, referenceFiles().at(path)) << path << " is truncated or differs";
  }

  const nlohmann::json j = parseJson(lps(predictArgs(folder) + " --json"));
  // A scan with both its files is skipped; one killed between its two files is redone.
  EXPECT_EQ(j["scans"].get<std::size_t>() + j["scans_skipped"].get<std::size_t>(), kScans);
  EXPECT_GE(j["scans"].get<std::size_t>(), kScans - done);
  EXPECT_LE(j["scans"].get<std::size_t>(), kScans - done + 1);
  EXPECT_EQ(filesUnder(folder), referenceFiles());
}

TEST_F(BatchCli, CompleteOutputsAreSkippedWrongSizedOnesRedoneAndForceRedoesAll) {
  const std::string folder = out("resume");
  fs::copy(reference(), folder, fs::copy_options::recursive);
  nlohmann::json j = parseJson(lps(predictArgs(folder) + " --json"));
  EXPECT_EQ(j["scans"], 0);
  EXPECT_EQ(j["scans_skipped"], kScans);

  // A label file of the wrong size (not one of ours, or an older scan) is done again.
  const std::string damaged = folder + "/sequences/03/predictions/000001.label";
  const uint32_t one = 10;
  test::writeRawFile(damaged, &one, sizeof one);
  j = parseJson(lps(predictArgs(folder) + " --json"));
  EXPECT_EQ(j["scans"], 1);
  EXPECT_EQ(j["scans_skipped"], kScans - 1);
  EXPECT_EQ(filesUnder(folder), referenceFiles());

  // Dated an hour back, so that a rewrite shows as a later time on any file system's clock.
  const std::string first = folder + "/sequences/00/predictions/000000.label";
  const auto before = fs::last_write_time(first) - std::chrono::hours(1);
  fs::last_write_time(first, before);
  j = parseJson(lps(predictArgs(folder) + " --force --json"));
  EXPECT_EQ(j["scans"], kScans);
  EXPECT_EQ(j["scans_skipped"], 0);
  EXPECT_GT(fs::last_write_time(first), before);
  EXPECT_EQ(filesUnder(folder), referenceFiles());
}

// Predictions that overlap the GT only in part, so TP IoUs are fractions that differ per scan.
std::string perturbedPredictions(const std::string& dataset, const std::string& root) {
  auto ds = SemanticKittiDataset::open(dataset);
  EXPECT_TRUE(ds);
  std::size_t scan_index = 0;
  for (const ScanEntry& e : ds->allScans()) {
    auto gt = readLabelFile(e.label_path);
    EXPECT_TRUE(gt) << gt.message();
    PanopticLabels pred = *gt;
    const uint32_t share = 10 + 7 * static_cast<uint32_t>(scan_index++);
    for (std::size_t i = 0; i < pred.size(); ++i) {
      const uint32_t h = static_cast<uint32_t>(i * 2654435761u) >> 24;  // 0..255
      if (h % 100 < share) pred.set(i, (h % 2) ? 40u : pred.semantic(i), (h % 2) ? 0u : 77u);
    }
    const fs::path folder = fs::path(root) / "sequences" / e.sequence / "predictions";
    fs::create_directories(folder);
    EXPECT_TRUE(writeLabelFile((folder / (e.frame + ".label")).string(), pred));
  }
  return root;
}

TEST_F(BatchCli, MpirunTwoRanksGiveByteIdenticalPredictionsAndEqualEvalFigures) {
  REQUIRE_MPIRUN();
  const std::string folder = out("mpi");
  const test::CommandResult r = mpirun2(predictArgs(folder) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(filesUnder(folder), referenceFiles());
  if (!LPS_TEST_LPS_WITH_MPI) GTEST_SKIP() << "lps built without MPI: ranks do not gather";
  const nlohmann::json j = nlohmann::json::parse(r.out);  // rank 0 alone prints
  EXPECT_EQ(j["ranks"], 2);
  EXPECT_EQ(j["scans"], kScans);  // every rank's timings gathered

  const std::string eval = "eval --json --dataset " + dataset() + " --predictions ";
  const nlohmann::json single = parseJson(lps(eval + reference()));
  EXPECT_EQ(parseJson(mpirun2(eval + folder)), single);

  // Figures with fractional TP IoUs: rank 0's merge of gathered tallies equals one process.
  const std::string preds = perturbedPredictions(dataset(), out("mpi-perturbed"));
  const std::string perturbed = eval + preds;
  const std::string whole = out("mpi.tallies");
  EXPECT_EQ(parseJson(mpirun2(perturbed + " --tallies-out " + whole)), parseJson(lps(perturbed)));
  EXPECT_NE(test::readWholeFileForTest(whole).find("evaluation_scans 4"), std::string::npos);
  EXPECT_NE(mpirun2(perturbed + " --shard 0/2").exit_code, 0);
}

TEST_F(BatchCli, EvalShardTalliesMergeToTheSingleRunFigures) {
  const std::string preds = perturbedPredictions(dataset(), out("perturbed"));
  const std::string eval = "eval --json --dataset " + dataset() + " --predictions " + preds;
  const nlohmann::json single = parseJson(lps(eval));
  ASSERT_GT(single["sq_mean"].get<double>(), 0.0) << "the test needs true positives";
  std::vector<std::string> tallies;
  for (int k = 0; k < 3; ++k) {
    tallies.push_back(out("shard" + std::to_string(k) + ".tallies"));
    const test::CommandResult r =
        lps(eval + " --shard " + std::to_string(k) + "/3 --tallies-out " + tallies.back());
    const nlohmann::json part = parseJson(r);
    EXPECT_EQ(part["scans"], k == 0 ? 2 : 1);  // 4 scans over 3 shards: 0 and 3, 1, 2
    EXPECT_NE(r.err.find("part of the evaluation"), std::string::npos) << r.err;
  }
  const nlohmann::json merged = parseJson(
      lps("eval --json --merge-tallies " + tallies[2] + " " + tallies[0] + " " + tallies[1]));
  EXPECT_EQ(merged, single);

  const test::CommandResult missing =
      lps("eval --json --merge-tallies " + tallies[0] + " " + tallies[1]);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("missing"), std::string::npos) << missing.err;
  // (The same shard given twice is refused too: test_batch's PanopticTallyFile tests.)
  // Shard-local outputs that need the whole evaluation are refused.
  EXPECT_EQ(lps(eval + " --shard 0/3 --border-iou").exit_code, 2);
}

}  // namespace
}  // namespace lps

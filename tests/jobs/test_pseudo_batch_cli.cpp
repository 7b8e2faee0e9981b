// Sharded pseudo-labelling end to end with the built `lps`: `pseudo generate --shard` covers
// every scan once and the set it assembles (labels, network labels, confidence, candidate tables,
// manifest) equals one process's; a killed generate re-run completes the set; complete scans
// are skipped, --force and other settings redo them; `pseudo search` under mpirun -np 2 and
// from merged --shard tallies gives one process's CSV and best setting.
// A simulated dataset (lps simulate) and a tiny random-weight model keep it fast.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "inference/WeightsFile.h"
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

nlohmann::json manifestOf(const std::string& root) {
  nlohmann::json j = nlohmann::json::parse(test::readWholeFileForTest(root + "/manifest.json"));
  j.erase("seconds");  // wall time, the one field that differs between runs
  return j;
}

// The CSV without its last column (seconds spent, which differ between runs).
std::string withoutSeconds(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

class PseudoBatchCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>();
    ASSERT_TRUE(test::makeSimulatedDatasetAndTinyModel(dataset(), model()));
    // Settings that let a random model's detections through, and one that does not.
    // (Axes not named keep the default grid's values.)
    std::ofstream(grid()) << "confidence_threshold: [0.0, 0.5]\noverlap_threshold: 1.0\n"
                             "softmax_threshold: 0.0\nmin_stuff_area: 32\n"
                             "rcnn_score_threshold: 0.05\nrpn_proposals: 50\n";
  }
  static void TearDownTestSuite() {
    delete reference_files_;
    reference_files_ = nullptr;
    dir_.reset();
  }

  static std::string dataset() { return dir_->file("sim"); }
  static std::string model() { return dir_->file("tiny.h5"); }
  static std::string grid() { return dir_->file("grid.yaml"); }
  static std::string reference() { return dir_->file("reference"); }
  static std::string generateArgs(const std::string& out, int p_limit = 5) {
    return "pseudo generate --p-limit " + std::to_string(p_limit) + " --model " + model() +
           " --dataset " + dataset() + " --out " + out;
  }
  static std::string searchArgs(const std::string& csv) {
    return "pseudo search --pq-cutoff 0 --model " + model() + " --dataset " + dataset() +
           " --grid " + grid() + " --out " + csv;
  }
  // One process's set, made when a test first needs it (the search tests do not).
  static const FileSet& referenceFiles() {
    if (!reference_files_) {
      const test::CommandResult single = lps(generateArgs(reference()));
      EXPECT_EQ(single.exit_code, 0) << single.err;
      reference_files_ = new FileSet(filesUnder(reference()));
    }
    return *reference_files_;
  }
  static constexpr std::size_t kScans = 4;

  std::string out(const std::string& name) const { return dir_->file(name); }

  // The set equals one process's: every file, and the manifest but for its wall time.
  static void expectReferenceSet(const std::string& folder) {
    EXPECT_EQ(filesUnder(folder), referenceFiles());
    EXPECT_EQ(manifestOf(folder), manifestOf(reference()));
  }

  static std::unique_ptr<test::TempDir> dir_;
  static FileSet* reference_files_;
};

std::unique_ptr<test::TempDir> PseudoBatchCli::dir_;
FileSet* PseudoBatchCli::reference_files_ = nullptr;

TEST_F(PseudoBatchCli, GenerateShardsCoverEveryScanOnceAndTheLastAssemblesTheSet) {
  // Per scan: labels and network labels (.label), confidence, candidate rows; per sequence the
  // table; the velodyne, poses and calib links read as files.
  EXPECT_EQ(test::filesEndingIn(referenceFiles(), ".label"), 2 * kScans);
  EXPECT_EQ(test::filesEndingIn(referenceFiles(), ".conf"), kScans);
  EXPECT_EQ(test::filesEndingIn(referenceFiles(), "candidates.csv"), 2u);
  const nlohmann::json manifest = manifestOf(reference());
  EXPECT_EQ(manifest["counts"]["scans"], kScans);

  const std::string folder = out("shards");
  auto scans = SemanticKittiDataset::open(dataset());
  ASSERT_TRUE(scans);
  const std::vector<ScanEntry> list = scans->allScans();
  std::size_t before = 0;
  for (int k = 0; k < 3; ++k) {
    const nlohmann::json j =
        parseJson(lps(generateArgs(folder) + " --shard " + std::to_string(k) + "/3 --json"));
    const std::size_t expected = test::expectShardWroteItsScans(folder, list, k, 3, "labels");
    EXPECT_EQ(j["scans_labelled"], expected);
    EXPECT_EQ(j["scans_skipped"], 0);
    const std::size_t now = test::filesEndingIn(filesUnder(folder), ".conf");
    EXPECT_EQ(now, before + expected) << "shard " << k << " labelled scans of another shard";
    before = now;
    // Only the shard that completes the set writes the tables and the manifest.
    const bool last = k == 2;
    EXPECT_EQ(j["merged"], last);
    EXPECT_EQ(j["scans_missing"], last ? 0 : kScans - now);
    EXPECT_EQ(fs::exists(folder + "/manifest.json"), last);
    EXPECT_EQ(fs::exists(folder + "/sequences/00/candidates.csv"), last);
    if (last) {
      EXPECT_EQ(j["scans"], kScans);  // the counts of the whole set
    }
  }
  expectReferenceSet(folder);
}

TEST_F(PseudoBatchCli, KilledGenerateRerunCompletesTheSet) {
  const std::string folder = out("killed");
  ASSERT_TRUE(test::killWhen({test::lpsBinary(), "pseudo", "generate", "--p-limit", "5", "--model",
                              model(), "--dataset", dataset(), "--out", folder},
                             [&] { return test::filesEndingIn(filesUnder(folder), ".csv") > 0; }))
      << "the job ended before it was killed";
  const FileSet partial = filesUnder(folder);
  const std::size_t done = test::filesEndingIn(partial, ".csv");
  ASSERT_GE(done, 1u);
  ASSERT_LT(done, kScans) << "killed too late to test a resume";
  EXPECT_FALSE(fs::exists(folder + "/manifest.json"));
  for (const auto& [path, bytes] : partial) {
    ASSERT_TRUE(referenceFiles().count(path)) << path;
    EXPECT_EQ(bytes, referenceFiles().at(path)) << path << " is truncated or differs";
  }
  const nlohmann::json j = parseJson(lps(generateArgs(folder) + " --json"));
  EXPECT_EQ(j["scans_labelled"].get<std::size_t>() + j["scans_skipped"].get<std::size_t>(), kScans);
  EXPECT_GE(j["scans_skipped"].get<std::size_t>(), done);  // a scan with its rows is complete
  EXPECT_TRUE(j["merged"]);
  expectReferenceSet(folder);
}

TEST_F(PseudoBatchCli, CompleteScansAreSkippedDamagedOnesRedoneForceAndOtherSettingsRedoAll) {
  const std::string folder = out("resume");
  referenceFiles();
  fs::copy(reference(), folder, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
  nlohmann::json j = parseJson(lps(generateArgs(folder) + " --json"));
  EXPECT_EQ(j["scans_labelled"], 0);
  EXPECT_EQ(j["scans_skipped"], kScans);
  EXPECT_EQ(j["scans"], kScans);

  // A network label file of the wrong size: that scan is done again.
  test::writeRawFile(folder + "/sequences/03/network_labels/000001.label", "x", 1);
  // Tables and manifest gone: --merge alone assembles them again, without the network.
  fs::remove(folder + "/manifest.json");
  fs::remove(folder + "/sequences/00/candidates.csv");
  j = parseJson(lps(generateArgs(folder) + " --merge --json"));
  EXPECT_FALSE(j["merged"]);
  EXPECT_EQ(j["scans_missing"], 1);
  EXPECT_FALSE(fs::exists(folder + "/manifest.json"));
  j = parseJson(lps(generateArgs(folder) + " --json"));
  EXPECT_EQ(j["scans_labelled"], 1);
  EXPECT_EQ(j["scans_skipped"], kScans - 1);
  expectReferenceSet(folder);
  fs::remove(folder + "/manifest.json");
  j = parseJson(lps(generateArgs(folder) + " --merge --json"));
  EXPECT_TRUE(j["merged"]);
  EXPECT_EQ(j["scans_labelled"], 0);
  expectReferenceSet(folder);

  j = parseJson(lps(generateArgs(folder) + " --force --json"));
  EXPECT_EQ(j["scans_labelled"], kScans);
  expectReferenceSet(folder);
  // Scans made with another P_limit are not complete for this one.
  j = parseJson(lps(generateArgs(folder, 6) + " --json"));
  EXPECT_EQ(j["scans_labelled"], kScans);
  EXPECT_EQ(manifestOf(folder)["p_limit"], 6);
  EXPECT_EQ(lps(generateArgs(folder) + " --merge --shard 0/2").exit_code, 2);
}

TEST_F(PseudoBatchCli, MpirunTwoRanksGenerateTheSetOfOneProcess) {
  REQUIRE_MPIRUN();
  const std::string folder = out("mpi-generate");
  const test::CommandResult r = mpirun2(generateArgs(folder) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expectReferenceSet(folder);
  if (!LPS_TEST_LPS_WITH_MPI) GTEST_SKIP() << "lps built without MPI: ranks do not gather";
  const nlohmann::json j = nlohmann::json::parse(r.out);  // rank 0 alone prints
  EXPECT_EQ(j["ranks"], 2);
  EXPECT_EQ(j["scans_labelled"], kScans);
  EXPECT_TRUE(j["merged"]);
}

TEST_F(PseudoBatchCli, SearchFromRanksOrMergedShardTalliesEqualsOneProcess) {
  const std::string single_csv = out("search/single.csv");
  const test::CommandResult single = lps(searchArgs(single_csv));
  ASSERT_TRUE(fs::exists(single_csv)) << single.err;
  const std::string expected = withoutSeconds(test::readWholeFileForTest(single_csv));
  ASSERT_EQ(std::count(expected.begin(), expected.end(), '\n'), 3) << expected;  // 2 settings
  const bool found = single.exit_code == 0;
  const std::string single_best = out("search/best-params.yaml");
  EXPECT_EQ(fs::exists(single_best), found);

  // Array jobs: each shard keeps its tallies; the merge gives one process's CSV and best.
  std::vector<std::string> tallies;
  for (int k = 0; k < 3; ++k) {
    tallies.push_back(out("search/shard" + std::to_string(k) + ".tallies"));
    const test::CommandResult part = lps(searchArgs(out("search/unused.csv")) + " --shard " +
                                         std::to_string(k) + "/3 --tallies-out " + tallies.back());
    EXPECT_EQ(part.exit_code, 0) << part.err;
  }
  EXPECT_FALSE(fs::exists(out("search/unused.csv")));  // a shard alone has no scores
  const std::string merged_csv = out("search-merged/merged.csv");
  const test::CommandResult merged =
      lps("pseudo search --pq-cutoff 0 --grid " + grid() + " --out " + merged_csv +
          " --merge-tallies " + tallies[2] + " " + tallies[0] + " " + tallies[1]);
  EXPECT_EQ(merged.exit_code, single.exit_code) << merged.err;
  EXPECT_EQ(withoutSeconds(test::readWholeFileForTest(merged_csv)), expected);
  if (found) {
    EXPECT_EQ(test::readWholeFileForTest(out("search-merged/best-params.yaml")),
              test::readWholeFileForTest(single_best));
  }
  const test::CommandResult missing = lps("pseudo search --grid " + grid() + " --out " +
                                          merged_csv + " --merge-tallies " + tallies[0]);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("missing"), std::string::npos) << missing.err;
  EXPECT_EQ(lps("pseudo search --merge-tallies " + tallies[0] + " " + tallies[1] + " " +
                tallies[2] + " --out " + merged_csv)
                .exit_code,
            2)
      << "tallies of another grid (the default) must be refused";

  if (!test::haveMpirun()) GTEST_SKIP() << "mpirun not installed (openmpi-bin)";
  if (!LPS_TEST_LPS_WITH_MPI) GTEST_SKIP() << "lps built without MPI: ranks do not gather";
  const std::string mpi_csv = out("search-mpi/mpi.csv");
  const test::CommandResult mpi = mpirun2(searchArgs(mpi_csv));
  EXPECT_EQ(mpi.exit_code == 0, found) << mpi.err;
  EXPECT_EQ(withoutSeconds(test::readWholeFileForTest(mpi_csv)), expected);
  if (found) {
    EXPECT_EQ(test::readWholeFileForTest(out("search-mpi/best-params.yaml")),
              test::readWholeFileForTest(single_best));
  }
}

}  // namespace
}  // namespace lps

// The bundled model and its card (resources/models/README.md) belong together: the card names
// the file's SHA-256 (checked exactly), and `lps predict` + `lps eval` with the file give the
// card's figures on the held-out simulated sequence (regenerated with the same seed) and on the
// real labelled scans (also read without remission, from the run's x y z PCDs of the same
// frames), each within kFigureTolerance percentage points.
//
// Why a tolerance: another BLAS, CPU (its summation order) or libm moves logits and simulated
// ranges in their last bits, and a point whose two top classes are that close flips. A few
// flipped points move the figures (printed to 0.1) by hundredths unless they carry a segment
// across the 0.5 IoU match threshold; 0.5 points leaves room for that and still catches a
// different model (the card's third training cycle moved held-out PQ by 9 points).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "inference/pseudo/Sha256.h"
#include "model/io/ResourcePaths.h"
#include "tests/support/RunCommand.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

constexpr double kFigureTolerance = 0.5;  // percentage points, each of the seven figures

std::string card() {
  std::ifstream in(resourcePath("models/README.md"));
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The seven headline figures of `lps eval`'s text output, as printed (one decimal).
std::vector<std::string> headline(const std::string& eval_text) {
  std::vector<std::string> out;
  for (const char* pattern :
       {R"(PQ +([0-9.]+) +PQ-dagger +([0-9.]+))", R"(SQ +([0-9.]+) +RQ +([0-9.]+))",
        R"(PQ th +([0-9.]+))", R"(PQ st +([0-9.]+))", R"(mIoU +([0-9.]+))"}) {
    std::smatch m;
    if (!std::regex_search(eval_text, m, std::regex(pattern))) return {};
    for (std::size_t g = 1; g < m.size(); ++g) out.push_back(m[g]);
  }
  return out;
}

// The card's row for a data set: PQ, PQ-dagger, SQ, RQ, PQ things, PQ stuff, mIoU.
std::vector<std::string> cardRow(const std::string& row_start) {
  const std::string text = card();
  const auto at = text.find("| " + row_start);
  if (at == std::string::npos) return {};
  std::istringstream row(text.substr(at, text.find('\n', at) - at));
  std::vector<std::string> cells;
  for (std::string cell; std::getline(row, cell, '|');) {
    cell.erase(0, cell.find_first_not_of(' '));
    cell.erase(cell.find_last_not_of(' ') + 1);
    if (!cell.empty()) cells.push_back(cell);
  }
  if (cells.size() != 8) return {};
  return std::vector<std::string>(cells.begin() + 1, cells.end());
}

// Each measured figure equals the card's within kFigureTolerance.
void expectFiguresNearCard(const std::vector<std::string>& measured,
                           const std::vector<std::string>& card_row) {
  ASSERT_EQ(measured.size(), card_row.size()) << "lps eval printed no headline figures";
  const char* names[] = {"PQ", "PQ-dagger", "SQ", "RQ", "PQ th", "PQ st", "mIoU"};
  for (std::size_t i = 0; i < card_row.size(); ++i) {
    EXPECT_NEAR(std::stod(measured[i]), std::stod(card_row[i]), kFigureTolerance)
        << names[i] << ": measured " << measured[i] << ", card " << card_row[i];
  }
}

std::vector<std::string> predictAndEvaluate(const test::TempDir& dir, const std::string& dataset) {
  const std::string model = resourcePath("models/efficientlps-lite.h5");
  const auto predicted =
      test::runCommand(test::lpsBinary() + " predict --model " + model + " --dataset " + dataset +
                       " --out " + dir.file("pred") + " --threads 1");
  EXPECT_EQ(predicted.exit_code, 0) << predicted.err;
  const auto evaluated = test::runCommand(test::lpsBinary() + " eval --dataset " + dataset +
                                          " --predictions " + dir.file("pred"));
  EXPECT_EQ(evaluated.exit_code, 0) << evaluated.err;
  return headline(evaluated.out);
}

TEST(BundledModel, TheCardNamesTheFilesSha256) {
  std::smatch m;
  const std::string text = card();
  ASSERT_TRUE(std::regex_search(text, m, std::regex("SHA-256 `([0-9a-f]{64})`")));
  auto digest = inference::sha256OfFile(resourcePath("models/efficientlps-lite.h5"));
  ASSERT_TRUE(digest) << digest.message();
  EXPECT_EQ(*digest, m[1].str());
}

TEST(BundledModel, ReproducesTheCardsHeldOutSimulatedFigures) {
  test::TempDir dir;
  const auto sim = test::runCommand(test::lpsBinary() + " simulate --out " + dir.file("heldout") +
                                    " --sequences 08 --scans 50 --seed 99");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto expected = cardRow("held-out simulated sequence 08");
  ASSERT_EQ(expected.size(), 7u);
  expectFiguresNearCard(predictAndEvaluate(dir, dir.file("heldout")), expected);
}

TEST(BundledModel, ReproducesTheCardsRealScanFigures) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const auto expected = cardRow("real SemanticKITTI 00/000000-000002");
  ASSERT_EQ(expected.size(), 7u);
  expectFiguresNearCard(predictAndEvaluate(dir, test::sharedData("semantickitti")), expected);
}

}  // namespace
TEST(BundledModel, ReproducesTheCardsRealScanFiguresWithoutRemission) {
  LPS_REQUIRE_SHARED_DATA();
  // Frames 0-2 of the real run are the labelled scans above stored as x y z PCDs: the same
  // points, no remission channel.
  test::TempDir dir;
  const std::filesystem::path run = test::sharedData("semantickitti_seq00_run/sequences/00");
  const std::filesystem::path set = dir.file("xyz/sequences/00");
  std::filesystem::create_directories(set / "velodyne");
  std::filesystem::create_directories(set / "labels");
  for (const std::string frame : {"000000", "000001", "000002"}) {
    std::filesystem::create_symlink(run / "velodyne" / (frame + ".pcd"),
                                    set / "velodyne" / (frame + ".pcd"));
    std::filesystem::create_symlink(run / "labels" / (frame + ".label"),
                                    set / "labels" / (frame + ".label"));
  }
  const auto expected = cardRow("the same real scans without remission");
  ASSERT_EQ(expected.size(), 7u);
  expectFiguresNearCard(predictAndEvaluate(dir, dir.file("xyz")), expected);
}

}  // namespace lps

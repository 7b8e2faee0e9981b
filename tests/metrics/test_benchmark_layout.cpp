// Pairing ground-truth and prediction files in the benchmark layout.

#include <gtest/gtest.h>

#include <filesystem>

#include "model/metrics/BenchmarkLayout.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {
namespace fs = std::filesystem;

void touch(const fs::path& p) {
  fs::create_directories(p.parent_path());
  const uint32_t v = 0;
  test::writeRawFile(p.string(), &v, sizeof(v));
}

struct Layout {
  test::TempDir dir;
  fs::path gt() const { return fs::path(dir.path()) / "gt"; }
  fs::path pred() const { return fs::path(dir.path()) / "pred"; }
  void addGt(const std::string& seq, const std::string& frame) {
    touch(gt() / "sequences" / seq / "labels" / (frame + ".label"));
  }
  void addPred(const std::string& seq, const std::string& frame) {
    touch(pred() / "sequences" / seq / "predictions" / (frame + ".label"));
  }
};

TEST(BenchmarkLayout, PairsFilesByNameInSequenceAndFrameOrder) {
  Layout l;
  for (const char* f : {"000001", "000000"}) {
    l.addGt("08", f);
    l.addPred("08", f);
  }
  l.addGt("05", "000000");
  l.addPred("05", "000000");
  fs::create_directories(l.gt() / "sequences" / "11" / "velodyne");  // no labels: not evaluated
  auto pairs = pairBenchmarkFiles(l.gt().string(), l.pred().string(), {});
  ASSERT_TRUE(pairs.isOk()) << pairs.message();
  ASSERT_EQ(pairs->size(), 3u);
  EXPECT_EQ((*pairs)[0].sequence, "05");
  EXPECT_EQ((*pairs)[1].frame, "000000");
  EXPECT_EQ((*pairs)[2].frame, "000001");
  EXPECT_EQ((*pairs)[2].pred_path,
            (l.pred() / "sequences" / "08" / "predictions" / "000001.label").string());
  auto only = pairBenchmarkFiles(l.gt().string(), l.pred().string(), {"08"});
  ASSERT_TRUE(only.isOk());
  EXPECT_EQ(only->size(), 2u);
}

TEST(BenchmarkLayout, MissingPredictionIsAnErrorNamingTheFile) {
  Layout l;
  l.addGt("08", "000000");
  l.addGt("08", "000001");
  l.addPred("08", "000000");
  auto pairs = pairBenchmarkFiles(l.gt().string(), l.pred().string(), {"08"});
  ASSERT_FALSE(pairs.isOk());
  EXPECT_NE(pairs.message().find("000001.label"), std::string::npos) << pairs.message();
  EXPECT_NE(pairs.message().find("missing prediction"), std::string::npos) << pairs.message();
}

TEST(BenchmarkLayout, ExtraPredictionIsACountMismatch) {
  Layout l;
  l.addGt("08", "000000");
  l.addPred("08", "000000");
  l.addPred("08", "000007");
  auto pairs = pairBenchmarkFiles(l.gt().string(), l.pred().string(), {"08"});
  ASSERT_FALSE(pairs.isOk());
  EXPECT_NE(pairs.message().find("2 prediction files for 1"), std::string::npos) << pairs.message();
}

TEST(BenchmarkLayout, MissingSequenceOrFolderIsAnError) {
  Layout l;
  l.addGt("08", "000000");
  EXPECT_FALSE(pairBenchmarkFiles(l.gt().string(), l.pred().string(), {"08"}).isOk());
  l.addPred("08", "000000");
  EXPECT_FALSE(pairBenchmarkFiles(l.gt().string(), l.pred().string(), {"09"}).isOk());
  EXPECT_FALSE(pairBenchmarkFiles((l.gt() / "nowhere").string(), l.pred().string(), {}).isOk());
}

}  // namespace
}  // namespace lps

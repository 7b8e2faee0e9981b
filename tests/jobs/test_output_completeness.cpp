// "Output complete" checks: point counts from .bin sizes, exact-size label files.

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "model/jobs/OutputCompleteness.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

TEST(OutputCompleteness, PointCountFromTheScanSize) {
  test::TempDir dir;
  const std::vector<LidarPoint> points(3);
  test::writeKittiBin(dir.file("a.bin"), points);
  auto n = scanPointCountFromSize(dir.file("a.bin"));
  ASSERT_TRUE(n) << n.message();
  EXPECT_EQ(*n, 3u);

  const std::vector<char> odd(50, 0);
  test::writeRawFile(dir.file("odd.bin"), odd.data(), odd.size());
  auto bad = scanPointCountFromSize(dir.file("odd.bin"));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("odd.bin"), std::string::npos) << bad.message();
  EXPECT_NE(bad.message().find("16"), std::string::npos) << bad.message();

  // nuScenes: x, y, z, intensity, ring (20 bytes a point); 60 bytes are 3 points, not 3.75.
  const std::vector<char> nuscenes(60, 0);
  test::writeRawFile(dir.file("a.pcd.bin"), nuscenes.data(), nuscenes.size());
  auto n_nuscenes = scanPointCountFromSize(dir.file("a.pcd.bin"));
  ASSERT_TRUE(n_nuscenes) << n_nuscenes.message();
  EXPECT_EQ(*n_nuscenes, 3u);
  test::writeRawFile(dir.file("a.pcd"), nuscenes.data(), nuscenes.size());
  EXPECT_FALSE(scanPointCountFromSize(dir.file("a.pcd")));  // a header: size says nothing

  auto missing = scanPointCountFromSize(dir.file("none.bin"));
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.message().find("none.bin"), std::string::npos);
}

TEST(OutputCompleteness, LabelFileIsCompleteOnlyAtFourBytesPerPoint) {
  test::TempDir dir;
  const std::vector<uint32_t> labels(7, 10);
  test::writeRawFile(dir.file("l.label"), labels.data(), 7 * 4);
  EXPECT_TRUE(labelFileComplete(dir.file("l.label"), 7));
  EXPECT_FALSE(labelFileComplete(dir.file("l.label"), 8));
  EXPECT_FALSE(labelFileComplete(dir.file("l.label"), 6));
  test::writeRawFile(dir.file("short.label"), labels.data(), 7 * 4 - 2);
  EXPECT_FALSE(labelFileComplete(dir.file("short.label"), 7));
  EXPECT_FALSE(labelFileComplete(dir.file("missing.label"), 7));
  std::filesystem::create_directories(dir.file("folder.label"));
  EXPECT_FALSE(labelFileComplete(dir.file("folder.label"), 0));
  test::writeRawFile(dir.file("empty.label"), labels.data(), 0);
  EXPECT_TRUE(labelFileComplete(dir.file("empty.label"), 0));
  EXPECT_TRUE(fileHasSize(dir.file("l.label"), 28));
}

}  // namespace
}  // namespace lps

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <algorithm>

#include "model/io/PointCloudReaders.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

std::string seq00(const std::string& f) { return test::sharedData("semantickitti/sequences/00/" + f); }

TEST(KittiBinReader, ReadsTheRealScan) {
  LPS_REQUIRE_SHARED_DATA();
  auto scan = readKittiBin(seq00("velodyne/000000.bin"));
  ASSERT_TRUE(scan) << scan.message();
  EXPECT_EQ(scan->size(), 124668u);
  EXPECT_FALSE(scan->hasRings());
  // Independent read of the first record.
  auto raw = test::readWholeFileForTest(seq00("velodyne/000000.bin"));
  float first[4];
  std::memcpy(first, raw.data(), 16);
  EXPECT_EQ(scan->points[0].x, first[0]);
  EXPECT_EQ(scan->points[0].intensity, first[3]);
  double mean_intensity = 0;
  for (const auto& p : scan->points) mean_intensity += p.intensity;
  EXPECT_NEAR(mean_intensity / scan->size(), 0.29, 0.02);  // REFERENCE.md: mean remission 0.29
}

TEST(KittiBinReader, RejectsSizeNotMultipleOf16) {
  test::TempDir dir;
  const std::vector<char> bytes(16 * 3 + 7, 0);
  test::writeRawFile(dir.file("bad.bin"), bytes.data(), bytes.size());
  auto scan = readKittiBin(dir.file("bad.bin"));
  ASSERT_FALSE(scan);
  EXPECT_NE(scan.message().find("bad.bin"), std::string::npos);
  EXPECT_NE(scan.message().find("multiple of 16"), std::string::npos);
  EXPECT_NE(scan.message().find("7 trailing bytes at offset 48"), std::string::npos);
}

TEST(KittiBinReader, RejectsEmptyMissingAndFolder) {
  test::TempDir dir;
  test::writeRawFile(dir.file("empty.bin"), "", 0);
  auto empty = readKittiBin(dir.file("empty.bin"));
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.message().find("empty"), std::string::npos);
  auto missing = readKittiBin(dir.file("nope.bin"));
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.message().find("no such file"), std::string::npos);
  auto folder = readKittiBin(dir.path());
  ASSERT_FALSE(folder);
  EXPECT_NE(folder.message().find("folder"), std::string::npos);
}

TEST(KittiBinReader, KeepsAndCountsNonFinitePoints) {
  test::TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  test::writeKittiBin(dir.file("nan.bin"),
                      {{1, 2, 3, 0.5f}, {nan, 0, 0, 0}, {0, inf, 0, 0}, {4, 5, 6, 0.1f}});
  auto scan = readKittiBin(dir.file("nan.bin"));
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->size(), 4u);
  EXPECT_EQ(scan->countNonFinite(), 2u);
  EXPECT_TRUE(std::isnan(scan->points[1].x));
}

TEST(NuScenesReader, ReadsRingsOfTheKeyframe) {
  LPS_REQUIRE_SHARED_DATA();
  auto scan = readPointCloud(test::sharedData(
      "nuscenes/samples/LIDAR_TOP/n008-2018-08-30-10-33-52-0400__LIDAR_TOP__1535639716699138.pcd.bin"));
  ASSERT_TRUE(scan) << scan.message();
  EXPECT_EQ(scan->size(), 34400u);
  ASSERT_TRUE(scan->hasRings());
  EXPECT_EQ(*std::max_element(scan->rings.begin(), scan->rings.end()), 31);
  for (const auto& p : scan->points) {
    EXPECT_GE(p.intensity, 0.f);
    EXPECT_LE(p.intensity, 1.f);
  }
}

TEST(NuScenesReader, RejectsSizeNotMultipleOf20) {
  test::TempDir dir;
  const std::vector<char> bytes(16 * 5, 0);  // 80 bytes: fine for KITTI, 4 records of nuScenes
  test::writeRawFile(dir.file("ok.pcd.bin"), bytes.data(), bytes.size());
  EXPECT_TRUE(readPointCloud(dir.file("ok.pcd.bin")));
  test::writeRawFile(dir.file("bad.pcd.bin"), bytes.data(), 70);
  auto bad = readPointCloud(dir.file("bad.pcd.bin"));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("multiple of 20"), std::string::npos);
}

TEST(PcdReader, ReadsAsciiWithIntensity) {
  test::TempDir dir;
  const std::string text =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\n"
      "COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n"
      "1 2 3 0.5\n-1.5 0 2 0.25\nnan nan nan 0\n";
  test::writeRawFile(dir.file("a.pcd"), text.data(), text.size());
  auto scan = readPcd(dir.file("a.pcd"));
  ASSERT_TRUE(scan) << scan.message();
  ASSERT_EQ(scan->size(), 3u);
  EXPECT_FLOAT_EQ(scan->points[1].x, -1.5f);
  EXPECT_FLOAT_EQ(scan->points[1].intensity, 0.25f);
  EXPECT_EQ(scan->countNonFinite(), 1u);
}

TEST(PcdReader, ReadsBinaryWithPackedRgbAndDoubles) {
  test::TempDir dir;
  std::string text =
      "VERSION 0.7\nFIELDS x y z rgb\nSIZE 8 8 8 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 2\n"
      "HEIGHT 1\nPOINTS 2\nDATA binary\n";
  for (int i = 0; i < 2; ++i) {
    const double xyz[3] = {1.0 + i, 2.0, -3.0};
    const uint32_t bits = (static_cast<uint32_t>(51 * (i + 1)) << 16) | 0x00FF00u;
    float rgb;
    std::memcpy(&rgb, &bits, 4);
    text.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
    text.append(reinterpret_cast<const char*>(&rgb), 4);
  }
  test::writeRawFile(dir.file("b.pcd"), text.data(), text.size());
  auto scan = readPcd(dir.file("b.pcd"));
  ASSERT_TRUE(scan) << scan.message();
  ASSERT_EQ(scan->size(), 2u);
  EXPECT_DOUBLE_EQ(scan->points[1].x, 2.0);
  EXPECT_FLOAT_EQ(scan->points[0].intensity, 51.f / 255.f);
  EXPECT_FLOAT_EQ(scan->points[1].intensity, 102.f / 255.f);
}

TEST(PcdReader, RejectsTruncatedAndCompressed) {
  test::TempDir dir;
  std::string text =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 10\nHEIGHT 1\nPOINTS 10\n"
      "DATA binary\n";
  text += std::string(12 * 3, '\0');
  test::writeRawFile(dir.file("t.pcd"), text.data(), text.size());
  auto truncated = readPcd(dir.file("t.pcd"));
  ASSERT_FALSE(truncated);
  EXPECT_NE(truncated.message().find("truncated"), std::string::npos);
  const std::string compressed = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA binary_compressed\n";
  test::writeRawFile(dir.file("c.pcd"), compressed.data(), compressed.size());
  auto c = readPcd(dir.file("c.pcd"));
  ASSERT_FALSE(c);
  EXPECT_NE(c.message().find("binary_compressed"), std::string::npos);
}

TEST(PcdReader, ReadsTheRealSemanticKittiPcd) {
  LPS_REQUIRE_SHARED_DATA();
  auto scan = readPointCloud(test::sharedData("kitti_raw/semantickitti_seq00_pcd/000003.pcd"));
  ASSERT_TRUE(scan) << scan.message();
  EXPECT_EQ(scan->size(), 124167u);
  EXPECT_EQ(scan->countNonFinite(), 0u);
  double mean = 0;
  for (const auto& p : scan->points) mean += p.intensity;
  EXPECT_NEAR(mean / scan->size(), 0.29, 0.05);  // red byte / 255 tracks the remission
}

}  // namespace
}  // namespace lps

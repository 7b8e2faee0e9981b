#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "model/io/PointCloudReaders.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

std::string seq00(const std::string& f) {
  return test::sharedData("semantickitti/sequences/00/" + f);
}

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
  auto scan = readPointCloud(
      test::sharedData("nuscenes/samples/LIDAR_TOP/"
                       "n008-2018-08-30-10-33-52-0400__LIDAR_TOP__1535639716699138.pcd.bin"));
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
  const std::string compressed =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA binary_compressed\n";
  test::writeRawFile(dir.file("c.pcd"), compressed.data(), compressed.size());
  auto c = readPcd(dir.file("c.pcd"));
  ASSERT_FALSE(c);
  EXPECT_NE(c.message().find("binary_compressed"), std::string::npos);
}

// --- regressions: header values that once crashed or misread (found with ASan, issue 21) -----

// A PCD header for fields x y z with the given SIZE / TYPE / COUNT / POINTS lines, then `data`.
std::string pcdWith(const std::string& size, const std::string& type, const std::string& count,
                    const std::string& points, const std::string& data_kind,
                    const std::string& data) {
  return "VERSION 0.7\nFIELDS x y z\nSIZE " + size + "\nTYPE " + type + "\nCOUNT " + count +
         "\nWIDTH 1\nHEIGHT 1\nPOINTS " + points + "\nDATA " + data_kind + "\n" + data;
}

// The parse ends in an error whose message contains `expected` (and throws nothing).
void expectRejected(const std::string& bytes, const std::string& expected) {
  Result<Scan> scan = badInput("not parsed");
  EXPECT_NO_THROW(scan = parsePcd(bytes, "f.pcd"));
  ASSERT_FALSE(scan) << "parsed " << scan->size() << " points";
  EXPECT_NE(scan.message().find(expected), std::string::npos) << scan.message();
  EXPECT_EQ(scan.message().rfind("f.pcd: ", 0), 0u) << "names the file: " << scan.message();
}

TEST(PcdReader, RejectsFieldSizesOtherThanOneTwoFourOrEightBytes) {
  // SIZE 16 once overran an 8-byte stack value in the binary reader.
  const std::string record(48, '\0');
  expectRejected(pcdWith("16 16 16", "U U U", "1 1 1", "1", "binary", record), "SIZE");
  expectRejected(pcdWith("4 4 3", "F F F", "1 1 1", "1", "binary", record), "SIZE 3 for TYPE F");
  expectRejected(pcdWith("4 4 2", "F F F", "1 1 1", "1", "binary", record), "expected 4 or 8");
  expectRejected(pcdWith("4 4 -4", "F F F", "1 1 1", "1", "binary", record), "'-4'");
  expectRejected(pcdWith("4 4 4", "F F Q", "1 1 1", "1", "binary", record), "TYPE Q");
}

TEST(PcdReader, RejectsACountOfZero) {
  // COUNT 0 once made the reader take a value from beyond the point's record.
  expectRejected(pcdWith("4 4 4", "F F F", "1 0 1", "1", "binary", std::string(8, '\0')),
                 "field 'y' has COUNT 0, expected 1 or more");
  expectRejected(pcdWith("4 4 4", "F F F", "1 1 x", "1", "ascii", "1 2 3\n"), "COUNT has 'x'");
}

TEST(PcdReader, AHugePointCountIsAnErrorNotAnAllocation) {
  // POINTS was once allocated before the data length was checked (std::bad_alloc escaped).
  for (const char* points : {"18446744073709551615", "1000000000000", "4000000000"}) {
    SCOPED_TRACE(points);
    expectRejected(pcdWith("4 4 4", "F F F", "1 1 1", points, "binary", std::string(12, '\0')),
                   std::string("header says ") + points);
    expectRejected(pcdWith("4 4 4", "F F F", "1 1 1", points, "ascii", "1 2 3\n"),
                   "holds at most 1 points");
  }
  expectRejected(pcdWith("4 4 4", "F F F", "1 1 1", "99999999999999999999", "binary", ""),
                 "POINTS has '99999999999999999999'");
  // WIDTH x HEIGHT that overflows, when POINTS is absent.
  expectRejected(
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4294967296\nHEIGHT 4294967296\n"
      "DATA binary\n",
      "WIDTH x HEIGHT is too large");
}

TEST(PcdReader, AGarbageAsciiValueIsAnErrorButNanAndInfAreValues) {
  // Garbage once became NaN silently, and "1.5abc" became 1.5.
  const std::string header = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 2\nDATA ascii\n";
  expectRejected(header + "1 2 3\n4 five 6\n", "point 1 field 'y' has 'five', expected a number");
  expectRejected(header + "1 2 3\n4 5 6.5abc\n", "point 1 field 'z' has '6.5abc'");
  // The elements of a COUNT 2 field after the first are checked too.
  expectRejected(
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 2\nPOINTS 1\nDATA ascii\n"
      "1 2 3 oops\n",
      "has 'oops'");
  Result<Scan> scan = parsePcd(header + "nan -inf 3\n1e2 -0.5 inf\n", "f.pcd");
  ASSERT_TRUE(scan) << scan.message();
  ASSERT_EQ(scan->size(), 2u);
  EXPECT_TRUE(std::isnan(scan->points[0].x));
  EXPECT_EQ(scan->points[0].y, -std::numeric_limits<float>::infinity());
  EXPECT_EQ(scan->points[1].x, 100.f);
  EXPECT_EQ(scan->points[1].y, -0.5f);
}

TEST(PcdReader, EightByteValuesBeyondFloatRangeBecomeInfinite) {
  std::string bytes = "FIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nPOINTS 1\nDATA binary\n";
  const double xyz[3] = {1e300, -1e300, 2.0};
  bytes.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  Result<Scan> scan = parsePcd(bytes, "f.pcd");
  ASSERT_TRUE(scan) << scan.message();
  EXPECT_EQ(scan->points[0].x, std::numeric_limits<float>::infinity());
  EXPECT_EQ(scan->points[0].y, -std::numeric_limits<float>::infinity());
  EXPECT_EQ(scan->points[0].z, 2.f);
}

TEST(PcdReader, SignedIntegerFieldsAreSignExtended) {
  std::string bytes = "FIELDS x y z\nSIZE 1 2 4\nTYPE I I I\nPOINTS 1\nDATA binary\n";
  const int8_t x = -3;
  const int16_t y = -300;
  const int32_t z = -70000;
  bytes.append(reinterpret_cast<const char*>(&x), 1);
  bytes.append(reinterpret_cast<const char*>(&y), 2);
  bytes.append(reinterpret_cast<const char*>(&z), 4);
  Result<Scan> scan = parsePcd(bytes, "f.pcd");
  ASSERT_TRUE(scan) << scan.message();
  EXPECT_EQ(scan->points[0].x, -3.f);
  EXPECT_EQ(scan->points[0].y, -300.f);
  EXPECT_EQ(scan->points[0].z, -70000.f);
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

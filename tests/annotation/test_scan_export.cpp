// Export of edited scans into a SemanticKITTI layout: KITTI .bin written (converted from PCD
// too), labels written, the sequence's poses and calibration carried along, bad pairs refused,
// cancelling stops cleanly, the count of exported scans returned.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "model/annotation/ScanExport.h"
#include "model/io/LabelFile.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

struct Source {
  test::TempDir dir;
  std::vector<ExportItem> items;
  Source() {
    fs::create_directories(dir.file("sequences/04/velodyne"));
    fs::create_directories(dir.file("sequences/04/labels"));
    test::writeRawFile(dir.file("sequences/04/poses.txt"), "1 0 0 0 0 1 0 0 0 0 1 0\n", 24);
    for (int k = 0; k < 2; ++k) {
      const std::string frame = "00000" + std::to_string(k);
      std::vector<LidarPoint> points;
      for (int i = 0; i < 10 + k; ++i) points.push_back({float(i), float(k), 0.5f, 0.1f});
      const std::string scan = dir.file("sequences/04/velodyne/" + frame + ".bin");
      const std::string labels = dir.file("sequences/04/labels/" + frame + ".label");
      test::writeKittiBin(scan, points);
      PanopticLabels l(std::vector<uint32_t>(points.size(), PanopticLabels::compose(10, k + 1)));
      EXPECT_TRUE(writeLabelFile(labels, l));
      items.push_back({"04", frame, scan, labels});
    }
  }
};

TEST(ScanExport, WritesScansLabelsAndPosesInSemanticKittiLayout) {
  Source source;
  test::TempDir out;
  std::vector<std::size_t> progress;
  const Result<std::size_t> exported =
      exportScans(source.items, out.path(), [&](std::size_t done, std::size_t total) {
        EXPECT_EQ(total, 2u);
        progress.push_back(done);
        return true;
      });
  ASSERT_TRUE(exported) << exported.message();
  EXPECT_EQ(*exported, 2u);
  EXPECT_EQ(progress, (std::vector<std::size_t>{1, 2}));
  for (const ExportItem& item : source.items) {
    const std::string base = out.file("sequences/04/");
    EXPECT_EQ(test::readWholeFileForTest(base + "velodyne/" + item.frame + ".bin"),
              test::readWholeFileForTest(item.scan_path));
    EXPECT_EQ(test::readWholeFileForTest(base + "labels/" + item.frame + ".label"),
              test::readWholeFileForTest(item.label_path));
  }
  EXPECT_EQ(test::readWholeFileForTest(out.file("sequences/04/poses.txt")),
            test::readWholeFileForTest(source.dir.file("sequences/04/poses.txt")));
  EXPECT_FALSE(fs::exists(out.file("sequences/04/calib.txt")));  // the source has none
}

TEST(ScanExport, RefusesLabelsOfAnotherLengthAndStopsWhenCancelled) {
  Source source;
  test::TempDir out;
  // Scan 1's labels belong to scan 0 (10 instead of 11 points).
  std::vector<ExportItem> wrong = source.items;
  wrong[1].label_path = source.items[0].label_path;
  const Status status = exportScans(wrong, out.path()).status();
  ASSERT_FALSE(status);
  EXPECT_NE(status.message().find("000000.label"), std::string::npos) << status.message();
  EXPECT_TRUE(fs::exists(out.file("sequences/04/labels/000000.label")));
  EXPECT_FALSE(fs::exists(out.file("sequences/04/velodyne/000001.bin")));

  test::TempDir cancelled;
  const Result<std::size_t> stopped =
      exportScans(source.items, cancelled.path(), [](std::size_t, std::size_t) { return false; });
  ASSERT_TRUE(stopped);
  EXPECT_EQ(*stopped, 1u);
  EXPECT_TRUE(fs::exists(cancelled.file("sequences/04/labels/000000.label")));
  EXPECT_FALSE(fs::exists(cancelled.file("sequences/04/velodyne/000001.bin")));
}

// A binary PCD v0.7 file with fields x y z only (no remission), as the real run's scans.
void writeXyzPcd(const std::string& path, const std::vector<float>& xyz) {
  const std::size_t n = xyz.size() / 3;
  std::string bytes =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
      "COUNT 1 1 1\nWIDTH " +
      std::to_string(n) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) +
      "\nDATA binary\n";
  bytes.append(reinterpret_cast<const char*>(xyz.data()), xyz.size() * sizeof(float));
  test::writeRawFile(path, bytes.data(), bytes.size());
}

TEST(ScanExport, ConvertsAPcdScanToKittiBinWithRemissionZero) {
  test::TempDir source;
  fs::create_directories(source.file("sequences/00/velodyne"));
  fs::create_directories(source.file("sequences/00/labels"));
  const std::vector<float> xyz = {1.5f, -2.f, 0.25f, 3.f, 4.f, -1.f, -7.5f, 0.f, 2.f};
  const std::string pcd = source.file("sequences/00/velodyne/000000.pcd");
  writeXyzPcd(pcd, xyz);
  const std::string labels = source.file("sequences/00/labels/000000.label");
  const PanopticLabels written(std::vector<uint32_t>{PanopticLabels::compose(40, 0),
                                                     PanopticLabels::compose(252, 3),
                                                     PanopticLabels::compose(60, 0)});
  ASSERT_TRUE(writeLabelFile(labels, written));

  test::TempDir out;
  const Result<std::size_t> exported = exportScans({{"00", "000000", pcd, labels}}, out.path());
  ASSERT_TRUE(exported) << exported.message();
  EXPECT_EQ(*exported, 1u);
  // 16 bytes per point: x, y, z as in the PCD, remission 0.
  const std::string bin = test::readWholeFileForTest(out.file("sequences/00/velodyne/000000.bin"));
  ASSERT_EQ(bin.size(), 3u * 16u);
  std::vector<float> records(12);
  std::memcpy(records.data(), bin.data(), bin.size());
  const std::vector<float> expected = {1.5f, -2.f, 0.25f, 0.f, 3.f, 4.f,
                                       -1.f, 0.f,  -7.5f, 0.f, 2.f, 0.f};
  EXPECT_EQ(records, expected);
  // The raw ids (moving-car, lane-marking) go out as they were saved.
  EXPECT_EQ(test::readWholeFileForTest(out.file("sequences/00/labels/000000.label")),
            test::readWholeFileForTest(labels));
}

}  // namespace
}  // namespace lps

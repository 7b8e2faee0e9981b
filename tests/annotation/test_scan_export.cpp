// Export of edited scans into a SemanticKITTI layout: bytes copied, labels written, the
// sequence's poses and calibration carried along, bad pairs refused, cancelling stops cleanly.

#include <gtest/gtest.h>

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
  ASSERT_TRUE(exportScans(source.items, out.path(), [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 2u);
    progress.push_back(done);
    return true;
  }));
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
  const Status status = exportScans(wrong, out.path());
  ASSERT_FALSE(status);
  EXPECT_NE(status.message().find("000000.label"), std::string::npos) << status.message();
  EXPECT_TRUE(fs::exists(out.file("sequences/04/labels/000000.label")));
  EXPECT_FALSE(fs::exists(out.file("sequences/04/velodyne/000001.bin")));

  test::TempDir cancelled;
  ASSERT_TRUE(
      exportScans(source.items, cancelled.path(), [](std::size_t, std::size_t) { return false; }));
  EXPECT_TRUE(fs::exists(cancelled.file("sequences/04/labels/000000.label")));
  EXPECT_FALSE(fs::exists(cancelled.file("sequences/04/velodyne/000001.bin")));
}

}  // namespace
}  // namespace lps

// Export from a PCD dataset (the real run, copied): every exported scan is a valid KITTI .bin
// (x, y, z as in the PCD, remission 0), the labels are the saved ones, the message says how many
// scans went out, and scans saved in the aggregation window are among them.

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "tests/support/ScanFiles.h"
#include "tests/widgets/StudioDatasets.h"
#include "widgets/editing/ClassPaletteDock.h"

namespace lps {
namespace {

constexpr int kScans = 4;  // frames 0-2 labelled, frame 3 not

TEST(StudioExport, PcdScansAndAggregationSavesExportAsVerifiedKittiBins) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_RUN_DATA();
  test::TempDir dir;
  test::copyRunScans(dir, kScans);
  auto window = test::openStudio(dir.path(), StudioOptions());
  // Scan 0 edited and saved in the main window.
  window->session()->palette()->setCurrentClass(30);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {0, 1, 2});
  ASSERT_TRUE(window->session()->saveLabels());

  // A box over the whole aggregated view edits all four scans; they are saved there.
  AggregateWindow* aggregate = test::openAggregationFromMenu(*window, kScans);
  ASSERT_NE(aggregate, nullptr);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(aggregate));
  aggregate->view()->renderNow();
  aggregate->setCurrentClass(70);
  const QRect all = aggregate->view()->rect().adjusted(2, 2, -2, -2);
  test::dragAggregateBox(*aggregate, all);
  ASSERT_EQ(aggregate->annotation()->dirtyScans().size(), static_cast<std::size_t>(kScans));
  auto saved = aggregate->save();
  ASSERT_TRUE(saved) << saved.message();
  ASSERT_EQ(*saved, static_cast<std::size_t>(kScans));
  aggregate->close();

  QSignalSpy finished(window->session(), &EditingSession::exportFinished);
  const std::string out = dir.file("export");
  ASSERT_TRUE(window->session()->exportEditedScans(QString::fromStdString(out)));
  ASSERT_TRUE(finished.wait(60000));
  ASSERT_TRUE(finished.front().at(0).toBool()) << finished.front().at(1).toString().toStdString();
  EXPECT_TRUE(
      finished.front().at(1).toString().startsWith(QString("exported %1 scans").arg(kScans)))
      << finished.front().at(1).toString().toStdString();

  const std::string source = dir.file("sequences/00/");
  const std::string exported = out + "/sequences/00/";
  for (int k = 0; k < kScans; ++k) {
    const std::string frame = test::frameName(k);
    Result<Scan> pcd = readPcd(source + "velodyne/" + frame + ".pcd");
    ASSERT_TRUE(pcd) << pcd.message();
    Result<Scan> bin = readKittiBin(exported + "velodyne/" + frame + ".bin");
    ASSERT_TRUE(bin) << bin.message();
    ASSERT_EQ(bin->size(), pcd->size()) << frame;
    for (std::size_t i = 0; i < bin->size(); ++i) {
      const LidarPoint& a = bin->points[i];
      const LidarPoint& b = pcd->points[i];
      ASSERT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z) << frame << " point " << i;
      ASSERT_EQ(a.intensity, 0.f) << frame << " point " << i;  // the run has no remission
    }
    EXPECT_EQ(test::readWholeFileForTest(exported + "labels/" + frame + ".label"),
              test::readWholeFileForTest(source + "labels/" + frame + ".label"))
        << frame;
  }
  EXPECT_EQ(test::readWholeFileForTest(exported + "poses.txt"),
            test::readWholeFileForTest(source + "poses.txt"));
}

}  // namespace
}  // namespace lps

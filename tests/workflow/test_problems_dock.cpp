// The Problems dock in the studio window on the real labelled run (sequence 00, frames 0-2, with
// poses): it lists what checkScanLabels and the sequence checks find, a click on a problem
// selects and frames its points, and a quick fix is one undo step that the next check confirms.

#include <QTableWidget>

#include "model/io/LabelFile.h"
#include "model/workflow/DatasetConsistency.h"
#include "model/workflow/ScanConsistency.h"
#include "tests/widgets/StudioDatasets.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/workflow/ProblemsDock.h"

namespace lps {
namespace {

constexpr uint32_t kRoad = 40;

int rowOf(const ProblemsDock& dock, ProblemKind kind, uint32_t instance) {
  for (std::size_t r = 0; r < dock.problems().size(); ++r) {
    if (dock.problems()[r].kind == kind && dock.problems()[r].instance == instance)
      return static_cast<int>(r);
  }
  return -1;
}

TEST(ProblemsDock, ListsClicksAndFixesOnTheRealRun) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  if (!test::haveRunData()) GTEST_SKIP() << "no real run at " << test::runSequence();
  test::TempDir dir;
  test::copyRunScans(dir, 3);
  // Plant a stuff point with an instance id in frame 1: a road point.
  const std::string label_path = dir.file("sequences/00/labels/000001.label");
  auto labels = readLabelFile(label_path);
  ASSERT_TRUE(labels.isOk()) << labels.message();
  uint32_t planted = 0;
  while (labels->semantic(planted) != kRoad) ++planted;
  labels->set(planted, kRoad, 7);
  ASSERT_TRUE(writeLabelFile(label_path, *labels).isOk());

  auto window = test::openStudio(dir.path(), StudioOptions());
  ProblemsDock* dock = ProblemsDock::of(window.get());
  ASSERT_NE(dock, nullptr);
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  dock->show();
  QTRY_VERIFY_WITH_TIMEOUT(!dock->isChecking() && !dock->problems().empty(), 60000);

  // The dock shows what the model finds: the scan's checks, then those against frame 0.
  const AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  auto expected =
      checkScanLabels(doc->scan(), doc->labels(), doc->schema(), dock->options(), "00/000001");
  auto dataset = SemanticKittiDataset::open(dir.path());
  ASSERT_TRUE(dataset.isOk());
  auto sequence = checkAgainstPreviousScan(*dataset, dataset->sequences()[0].scans[1], doc->scan(),
                                           doc->labels(), doc->schema());
  ASSERT_TRUE(sequence.isOk()) << sequence.message();
  expected.insert(expected.end(), sequence->begin(), sequence->end());
  EXPECT_EQ(dock->problems(), expected);
  EXPECT_EQ(dock->table()->rowCount(), static_cast<int>(expected.size()));

  const int row = rowOf(*dock, ProblemKind::kStuffWithInstance, 7);
  ASSERT_GE(row, 0);
  EXPECT_EQ(dock->problems()[row].points, std::vector<uint32_t>{planted});

  // A click selects the point and centres the 3D view on it.
  QTableWidget* table = dock->table();
  table->scrollToItem(table->item(row, 0));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {},
                    table->visualItemRect(table->item(row, 0)).center());
  EXPECT_EQ(window->selection()->selectedPoints(), std::vector<int32_t>{int32_t(planted)});
  const std::array<double, 3> focal = window->cloudView()->currentCamera().focal_point;
  const LidarPoint& p = doc->scan().points[planted];
  EXPECT_NEAR(focal[0], p.x, 1e-4);
  EXPECT_NEAR(focal[1], p.y, 1e-4);
  EXPECT_NEAR(focal[2], p.z, 1e-4);

  // The quick fix: one undo step, and the re-check no longer lists the problem.
  EXPECT_EQ(dock->fixName(row), "Clear the instance id");
  const std::size_t steps = doc->history().size();
  ASSERT_TRUE(dock->applyFix(row));
  EXPECT_EQ(doc->history().size(), steps + 1);
  EXPECT_EQ(doc->labels().raw(planted), kRoad);
  QTRY_VERIFY_WITH_TIMEOUT(!dock->isChecking() && dock->problems().size() < expected.size(), 60000);
  EXPECT_LT(rowOf(*dock, ProblemKind::kStuffWithInstance, 7), 0);

  ASSERT_TRUE(window->editing()->undo());
  EXPECT_EQ(doc->labels().raw(planted), PanopticLabels::compose(kRoad, 7));
  QTRY_VERIFY_WITH_TIMEOUT(
      !dock->isChecking() && rowOf(*dock, ProblemKind::kStuffWithInstance, 7) >= 0, 60000);
  EXPECT_EQ(dock->problems(), expected);
}

}  // namespace
}  // namespace lps

// Issue 19, item 9: the navigator shows a scan's marks together (labelled, predicted, edited and
// not saved, saved), kept right through an edit, a save, a prediction, an undo back to the saved
// labels and a recovered autosave journal. Before, one status replaced the other ("predicted"
// hid "labelled"; a recovered scan with unsaved edits read "labelled").

#include <gtest/gtest.h>

#include <QFontMetrics>
#include <QHeaderView>
#include <QTreeWidget>
#include <filesystem>

#include "model/annotation/EditJournal.h"
#include "tests/widgets/StudioDatasets.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/navigator/ScanNavigatorDock.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

QTreeWidgetItem* scanItem(ScanNavigatorDock* navigator, int index) {
  auto* tree = navigator->findChild<QTreeWidget*>();
  if (!tree) return nullptr;
  for (int s = 0; s < tree->topLevelItemCount(); ++s) {
    QTreeWidgetItem* sequence = tree->topLevelItem(s);
    for (int k = 0; k < sequence->childCount(); ++k) {
      if (sequence->child(k)->data(0, Qt::UserRole + 1).toInt() == index) return sequence->child(k);
    }
  }
  return nullptr;
}

// The compact marks in the status column and the words of its tooltip, as one string.
std::string shown(ScanNavigatorDock* navigator, int index) {
  QTreeWidgetItem* item = scanItem(navigator, index);
  if (!item) return "no row";
  return (item->text(1) + " | " + item->toolTip(1)).toStdString();
}

TEST(NavigatorStates, MarksHoldTogetherThroughEditSavePredictAndUndo) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 2);
  auto window = test::openStudio(dir.path(), StudioOptions());
  ScanNavigatorDock* navigator = window->navigator();
  EXPECT_EQ(navigator->statusText(0), "labelled");
  EXPECT_EQ(shown(navigator, 0), "L··· | labelled");

  window->session()->palette()->setCurrentClass(81);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {0, 1, 2});
  EXPECT_EQ(shown(navigator, 0), "L·E· | labelled, edited (unsaved)");
  EXPECT_EQ(shown(navigator, 1), "L··· | labelled") << "only the edited scan";

  QTest::keyClick(window.get(), Qt::Key_S, Qt::ControlModifier);
  EXPECT_FALSE(window->editing()->isDirty());
  EXPECT_EQ(shown(navigator, 0), "L··S | labelled, saved");

  const PanopticLabels prediction = window->editing()->document()->labels();
  ASSERT_TRUE(window->attachPrediction(0, prediction, std::vector<float>(prediction.size(), 0.5f)));
  EXPECT_EQ(shown(navigator, 0), "LP·S | labelled, predicted, saved");

  window->editing()->applyToPoints(StrokeMode::kAssignClass, {3});
  EXPECT_EQ(shown(navigator, 0), "LPES | labelled, predicted, edited (unsaved), saved");
  // Undo back to the saved labels: nothing is unsaved any more.
  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_FALSE(window->editing()->isDirty());
  EXPECT_EQ(shown(navigator, 0), "LP·S | labelled, predicted, saved");
  EXPECT_EQ(navigator->statusText(0), "labelled, predicted, saved");
}

TEST(NavigatorStates, AnUnlabelledScanBecomesLabelledWhenSaved) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  fs::remove(dir.file("sequences/00/labels/000000.label"));
  auto window = test::openStudio(dir.path(), StudioOptions());
  ScanNavigatorDock* navigator = window->navigator();
  EXPECT_EQ(shown(navigator, 0), "···· | unlabelled");
  window->session()->palette()->setCurrentClass(40);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {0, 1, 2});
  EXPECT_EQ(shown(navigator, 0), "··E· | unlabelled, edited (unsaved)");
  ASSERT_TRUE(window->session()->saveLabels());
  EXPECT_EQ(shown(navigator, 0), "L··S | labelled, saved");
}

TEST(NavigatorStates, DiscardedEditsLeaveNoMark) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 2);
  auto window = test::openStudio(dir.path(), StudioOptions().unsavedAnswer("discard"));
  ScanNavigatorDock* navigator = window->navigator();
  window->session()->palette()->setCurrentClass(81);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {0, 1, 2});
  EXPECT_EQ(shown(navigator, 0), "L·E· | labelled, edited (unsaved)");
  QSignalSpy shown_spy(window.get(), &MainWindow::scanShown);
  window->showScan(1);  // the unsaved edits are discarded
  ASSERT_TRUE(test::waitForScan(*window, shown_spy, 1));
  EXPECT_EQ(shown(navigator, 0), "L··· | labelled");
}

TEST(NavigatorStates, ARecoveredJournalShowsAsUnsavedEdits) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 2);
  const std::string label_path = dir.file("sequences/00/labels/000001.label");
  {
    // Scan 1 edited and left with its journal, as a killed session leaves it.
    auto window = test::openStudio(dir.path(), StudioOptions());
    QSignalSpy shown_spy(window.get(), &MainWindow::scanShown);
    window->showScan(1);
    ASSERT_TRUE(test::waitForScan(*window, shown_spy, 1));
    window->session()->palette()->setCurrentClass(81);
    window->editing()->applyToPoints(StrokeMode::kAssignClass, {5, 6, 7});
    ASSERT_TRUE(QTest::qWaitFor([&] { return fs::exists(journalPathFor(label_path)); }));
    window->editing()->close(false);
  }
  auto window = test::openStudio(dir.path(), StudioOptions().recoveryAnswer("recover"));
  ScanNavigatorDock* navigator = window->navigator();
  EXPECT_EQ(shown(navigator, 1), "L··· | labelled");
  QSignalSpy shown_spy(window.get(), &MainWindow::scanShown);
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown_spy, 1));
  ASSERT_TRUE(window->editing()->isDirty()) << "the journal was recovered";
  EXPECT_EQ(shown(navigator, 1), "L·E· | labelled, edited (unsaved)");
  window->editing()->close(true);
}

TEST(NavigatorStates, ScanNamesAndMarksKeepTheirRoomBesideTheReviewColumns) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  auto* tree = window->navigator()->findChild<QTreeWidget*>();
  ASSERT_NE(tree, nullptr);
  ASSERT_EQ(tree->columnCount(), 4);
  EXPECT_EQ(tree->headerItem()->text(2), "Review");
  EXPECT_EQ(tree->headerItem()->text(3), "Assignee");
  QTreeWidgetItem* item = scanItem(window->navigator(), 0);
  ASSERT_NE(item, nullptr);
  // Each cell holds its text whole: the frame's six digits beside the sequence's indentation,
  // and the four marks.
  const QFontMetrics names(item->font(0)), marks(item->font(1));
  EXPECT_GE(tree->columnWidth(0), 2 * tree->indentation() + names.horizontalAdvance("000000"));
  EXPECT_GE(tree->columnWidth(1), marks.horizontalAdvance("LPES"));
  EXPECT_FALSE(tree->headerItem()->toolTip(1).isEmpty()) << "the header says what L P E S mean";
}

}  // namespace
}  // namespace lps

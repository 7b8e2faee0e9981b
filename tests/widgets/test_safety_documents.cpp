// One scan's labels between the main window and the aggregation window, and label files changed
// on disk: the exact scenario of issue 19 (edit and save in the aggregation window, close it,
// edit the same scan in the main window, save: the aggregation's edits are kept), and a file
// changed by someone else before a save (refused, kept as theirs, or saved as a copy), in the
// main window and in the aggregation window.

#include <gtest/gtest.h>

#include <QPointer>
#include <QSignalSpy>
#include <QTest>
#include <filesystem>

#include "model/io/LabelFile.h"
#include "tests/support/ScanFiles.h"
#include "tests/widgets/StudioDatasets.h"
#include "widgets/editing/ClassPaletteDock.h"

namespace lps {
namespace {

PanopticLabels readLabels(const std::string& path) {
  Result<PanopticLabels> labels = readLabelFile(path);
  EXPECT_TRUE(labels) << labels.message();
  return labels ? *labels : PanopticLabels();
}

TEST(StudioDocuments, AggregationEditsSurviveAnEditAndSaveOfTheSameScanInTheMainWindow) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_RUN_DATA();
  test::TempDir dir;
  test::copyRunScans(dir, 3);
  const std::string label_path = dir.file("sequences/00/labels/000000.label");
  auto window = test::openStudio(dir.path(), StudioOptions());

  AggregateWindow* aggregate = test::openAggregationFromMenu(*window, 3);
  ASSERT_NE(aggregate, nullptr);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(aggregate));
  aggregate->view()->renderNow();
  aggregate->setCurrentClass(70);  // vegetation
  const QRect middle = aggregate->view()->rect().adjusted(200, 150, -200, -150);
  test::dragAggregateBox(*aggregate, middle);
  const PanopticLabels aggregated = aggregate->annotation()->document(0).labels();
  ASSERT_NE(aggregated.values(), readLabels(label_path).values()) << "the box edited scan 0";
  ASSERT_TRUE(aggregate->save());
  ASSERT_EQ(readLabels(label_path).values(), aggregated.values());
  aggregate->close();

  // The main window shows what the aggregation saved, and its own edit goes on top of it.
  AnnotationController* editing = window->editing();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return editing->document()->labels().values() == aggregated.values(); }, 10000));
  window->session()->palette()->setCurrentClass(30);
  editing->applyToPoints(StrokeMode::kAssignClass, {10, 11, 12});
  ASSERT_TRUE(window->session()->saveLabels());
  std::vector<uint32_t> expected = aggregated.values();
  for (uint32_t i : {10u, 11u, 12u}) expected[i] = PanopticLabels::compose(30, 0);
  EXPECT_EQ(readLabels(label_path).values(), expected);
}

// Issue 19 item 1 with one document per scan: the aggregation window's box edit is at once the
// main window's labels of scan 0 (no save, no reload), the navigator marks the touched scans
// edited, and a main-window edit and save writes both edits; a later save from the aggregation
// window writes the same document and asks nothing.
TEST(StudioDocuments, OneDocumentPerScanIsSharedByTheMainAndTheAggregationWindow) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_RUN_DATA();
  test::TempDir dir;
  test::copyRunScans(dir, 3);
  const std::string label_path = dir.file("sequences/00/labels/000000.label");
  const std::vector<uint32_t> before = readLabels(label_path).values();
  auto window = test::openStudio(dir.path(), StudioOptions());
  window->session()->palette()->setCurrentClass(70);  // vegetation

  AggregateWindow* aggregate = test::openAggregationFromMenu(*window, 3);
  ASSERT_NE(aggregate, nullptr);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(aggregate));
  aggregate->view()->renderNow();
  EXPECT_EQ(aggregate->currentClass(), 70u) << "strokes start with the main palette's class";
  AnnotationController* editing = window->editing();
  ASSERT_EQ(&aggregate->annotation()->document(0), editing->document()) << "one document";

  const QRect middle = aggregate->view()->rect().adjusted(200, 150, -200, -150);
  test::dragAggregateBox(*aggregate, middle);
  const std::vector<uint32_t> aggregated = aggregate->annotation()->document(0).labels().values();
  ASSERT_NE(aggregated, before) << "the box edited scan 0";
  EXPECT_EQ(editing->document()->labels().values(), aggregated) << "shown without a reload";
  EXPECT_TRUE(editing->isDirty());
  for (std::size_t s = 0; s < 3; ++s) {
    const bool touched = aggregate->annotation()->document(s).isDirty();
    EXPECT_EQ(window->catalogue()->state(s).edited, touched) << "scan " << s;
  }

  // A main-window edit on top, saved from the main window: the file holds both edits.
  window->session()->palette()->setCurrentClass(30);
  editing->applyToPoints(StrokeMode::kAssignClass, {10, 11, 12});
  std::vector<uint32_t> expected = aggregated;
  for (uint32_t i : {10u, 11u, 12u}) expected[i] = PanopticLabels::compose(30, 0);
  EXPECT_EQ(aggregate->annotation()->document(0).labels().values(), expected);
  ASSERT_TRUE(window->session()->saveLabels());
  EXPECT_EQ(readLabels(label_path).values(), expected);
  // The aggregation window saves the other scans; scan 0 is clean and equal to its file.
  ASSERT_TRUE(aggregate->save());
  EXPECT_EQ(readLabels(label_path).values(), expected);
  EXPECT_FALSE(std::filesystem::exists(dir.file("sequences/00/labels/000000.mine.label")));
  aggregate->close();
  EXPECT_EQ(editing->document()->labels().values(), expected);
}

// Undo across windows: the main window's undo on scan 0 takes back its own edit, then the
// aggregation's step on that scan; the aggregation window then refuses its group undo (the scan's
// history no longer matches) and changes nothing.
TEST(StudioDocuments, UndoInTheMainWindowReachesTheAggregationStepOfItsScan) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_RUN_DATA();
  test::TempDir dir;
  test::copyRunScans(dir, 3);
  auto window = test::openStudio(dir.path(), StudioOptions());
  window->session()->palette()->setCurrentClass(70);
  const std::vector<uint32_t> before = window->editing()->document()->labels().values();
  AggregateWindow* aggregate = test::openAggregationFromMenu(*window, 3);
  ASSERT_NE(aggregate, nullptr);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(aggregate));
  aggregate->view()->renderNow();
  test::dragAggregateBox(*aggregate, aggregate->view()->rect().adjusted(200, 150, -200, -150));
  ASSERT_TRUE(aggregate->annotation()->document(0).isDirty());
  const std::vector<uint32_t> aggregated = window->editing()->document()->labels().values();

  window->session()->palette()->setCurrentClass(30);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {10, 11, 12});
  window->undoAction()->trigger();
  EXPECT_EQ(window->editing()->document()->labels().values(), aggregated);
  window->undoAction()->trigger();
  EXPECT_EQ(window->editing()->document()->labels().values(), before);
  const Status refused = aggregate->undo();
  EXPECT_FALSE(refused);
  EXPECT_NE(refused.message().find("edited outside the aggregate"), std::string::npos);
  EXPECT_EQ(window->editing()->document()->labels().values(), before);
  window->redoAction()->trigger();
  EXPECT_EQ(window->editing()->document()->labels().values(), aggregated);
  EXPECT_TRUE(aggregate->undo()) << "the histories match again";
  EXPECT_EQ(window->editing()->document()->labels().values(), before);
}

// Discard in the main window (a scan switch answered "discard") while the aggregation window
// shows the same scan: the edits leave the one document, so the aggregation window neither shows
// nor saves them (they stayed there, unsaved and without their journal).
TEST(StudioDocuments, DiscardInTheMainWindowTakesTheEditsOutOfTheAggregationToo) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_RUN_DATA();
  test::TempDir dir;
  test::copyRunScans(dir, 3);
  const std::string label_path = dir.file("sequences/00/labels/000000.label");
  const std::vector<uint32_t> on_disk = readLabels(label_path).values();
  auto window = test::openStudio(dir.path(), StudioOptions().unsavedAnswer("discard"));
  AggregateWindow* aggregate = test::openAggregationFromMenu(*window, 3);
  ASSERT_NE(aggregate, nullptr);
  window->session()->palette()->setCurrentClass(30);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {10, 11, 12});
  const AnnotationDocument& shared = aggregate->annotation()->document(0);
  ASSERT_NE(shared.labels().values(), on_disk) << "the aggregation shows the main window's edit";

  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  EXPECT_EQ(shared.labels().values(), on_disk);
  EXPECT_FALSE(shared.isDirty());
  EXPECT_FALSE(window->catalogue()->state(0).edited);
  EXPECT_FALSE(aggregate->annotation()->isDirty());
  ASSERT_TRUE(aggregate->save());
  EXPECT_EQ(readLabels(label_path).values(), on_disk);
}

// Discard when closing the aggregation window, after a main-window edit on top of its box on
// scan 0 (which makes its group undo refuse there): the main window is left with the labels on
// disk, not with the aggregation's edits that nobody holds any more.
TEST(StudioDocuments, DiscardInTheAggregationWindowLeavesTheMainWindowOnTheSavedLabels) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_RUN_DATA();
  test::TempDir dir;
  test::copyRunScans(dir, 3);
  const std::string label_path = dir.file("sequences/00/labels/000000.label");
  const std::vector<uint32_t> on_disk = readLabels(label_path).values();
  auto window = test::openStudio(dir.path(), StudioOptions().unsavedAnswer("discard"));
  window->session()->palette()->setCurrentClass(70);
  AggregateWindow* aggregate = test::openAggregationFromMenu(*window, 3);
  ASSERT_NE(aggregate, nullptr);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(aggregate));
  aggregate->view()->renderNow();
  test::dragAggregateBox(*aggregate, aggregate->view()->rect().adjusted(200, 150, -200, -150));
  AnnotationController* editing = window->editing();
  ASSERT_NE(editing->document()->labels().values(), on_disk) << "the box edited scan 0";
  window->session()->palette()->setCurrentClass(30);
  editing->applyToPoints(StrokeMode::kAssignClass, {10, 11, 12});

  QPointer<AggregateWindow> closing(aggregate);
  ASSERT_TRUE(aggregate->close());
  EXPECT_EQ(editing->document()->labels().values(), on_disk);
  EXPECT_FALSE(editing->isDirty());
  EXPECT_FALSE(window->catalogue()->state(0).edited);
  EXPECT_FALSE(window->catalogue()->state(1).edited);
  ASSERT_TRUE(QTest::qWaitFor([&] { return closing.isNull(); }));
}

// A dataset with scan 0 whose label file someone else rewrote (every point vegetation) after the
// main window read it and made an edit.
struct ChangedOnDisk {
  test::TempDir dir;
  std::string label_path = dir.file("sequences/00/labels/000000.label");
  PanopticLabels theirs;
  std::unique_ptr<MainWindow> window;
  explicit ChangedOnDisk(const QString& answer) {
    test::copyLabelledScans(dir, 1);
    window = test::openStudio(dir.path(), StudioOptions().diskChangeAnswer(answer));
    window->session()->palette()->setCurrentClass(30);
    window->editing()->applyToPoints(StrokeMode::kAssignClass, {5, 6});
    theirs = PanopticLabels(window->editing()->document()->size(), PanopticLabels::compose(70, 0));
    EXPECT_TRUE(writeLabelFile(label_path, theirs));
  }
};

TEST(StudioDocuments, ASaveOverAFileChangedOnDiskIsRefusedWithoutAnAnswer) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  ChangedOnDisk data{QString()};  // no dialogs in tests: nobody to ask, so nothing is replaced
  EXPECT_FALSE(data.window->session()->saveLabels());
  EXPECT_EQ(readLabels(data.label_path).values(), data.theirs.values());
  EXPECT_TRUE(data.window->editing()->isDirty());  // the edits are kept
  EXPECT_EQ(data.window->editing()->document()->labels().semantic(5), 30u);
}

// The copy leaves the document the scan's: the edits are still not in 000000.label, so the
// navigator keeps following them (it stopped at the copy, whose path it did not know), an undo
// back to the labels read clears the mark, and the next save asks again.
TEST(StudioDocuments, SaveACopyKeepsTheirFileAndWritesTheEditsBesideIt) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  ChangedOnDisk data{"copy"};
  AnnotationController* editing = data.window->editing();
  const std::vector<uint32_t> mine = editing->document()->labels().values();
  ASSERT_TRUE(data.window->session()->saveLabels());
  EXPECT_EQ(readLabels(data.label_path).values(), data.theirs.values());
  const std::string copy = data.dir.file("sequences/00/labels/000000.mine.label");
  EXPECT_EQ(readLabels(copy).values(), mine);
  EXPECT_EQ(editing->document()->labelPath(), data.label_path);
  EXPECT_TRUE(editing->isDirty()) << "000000.label does not hold the edits";
  EXPECT_TRUE(data.window->catalogue()->state(0).edited);
  EXPECT_FALSE(data.window->catalogue()->state(0).saved);

  // Another edit, then undo to the labels read: the navigator follows both.
  data.window->session()->palette()->setCurrentClass(40);
  editing->applyToPoints(StrokeMode::kAssignClass, {7});
  EXPECT_TRUE(data.window->catalogue()->state(0).edited);
  data.window->undoAction()->trigger();
  data.window->undoAction()->trigger();
  EXPECT_FALSE(editing->isDirty());
  EXPECT_FALSE(data.window->catalogue()->state(0).edited);
  // The copy kept what it was written with; their file is still theirs.
  EXPECT_EQ(readLabels(copy).values(), mine);
  EXPECT_EQ(readLabels(data.label_path).values(), data.theirs.values());
}

// Save As into another dataset (Ctrl+Shift+S): the navigator's row of the scan keeps following
// its document (it lost it: the document's path had moved out of the dataset).
TEST(StudioDocuments, TheNavigatorFollowsAScanSavedIntoAnotherDataset) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  const std::vector<uint32_t> read =
      readLabels(dir.file("sequences/00/labels/000000.label")).values();
  window->session()->palette()->setCurrentClass(30);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {5, 6});
  ASSERT_TRUE(window->catalogue()->state(0).edited);
  ASSERT_TRUE(window->session()->saveLabelsToDataset(QString::fromStdString(dir.file("out"))));
  EXPECT_FALSE(window->catalogue()->state(0).edited);
  EXPECT_TRUE(window->catalogue()->state(0).saved);
  EXPECT_EQ(readLabels(dir.file("sequences/00/labels/000000.label")).values(), read);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {7});
  EXPECT_TRUE(window->catalogue()->state(0).edited) << "an edit after the Save As";
  window->undoAction()->trigger();
  EXPECT_FALSE(window->catalogue()->state(0).edited) << "back to what was saved";
}

TEST(StudioDocuments, KeepTheirsReloadsTheFileAndDropsTheEdits) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  ChangedOnDisk data{"theirs"};
  ASSERT_TRUE(data.window->session()->saveLabels());
  EXPECT_EQ(readLabels(data.label_path).values(), data.theirs.values());
  EXPECT_EQ(data.window->editing()->document()->labels().values(), data.theirs.values());
  EXPECT_FALSE(data.window->editing()->isDirty());
}

TEST(StudioDocuments, OverwriteReplacesTheirFileWithTheEdits) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  ChangedOnDisk data{"overwrite"};
  const std::vector<uint32_t> mine = data.window->editing()->document()->labels().values();
  ASSERT_TRUE(data.window->session()->saveLabels());
  EXPECT_EQ(readLabels(data.label_path).values(), mine);
}

// Keep theirs in the aggregation window (issue 20): while the window holds edits of scans 0-2,
// another annotator saves scan 1 behind its back. Save with the answer "theirs" reloads scan 1
// only: its labels in the window are the file's point by point (and in the main window, which
// shares the document), scans 0 and 2 are saved with the edits, and Undo brings back the edits
// of scan 1 that were dropped.
TEST(StudioDocuments, AggregationKeepTheirsReloadsTheChangedScanAndSavesTheOthers) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_RUN_DATA();
  test::TempDir dir;
  test::copyRunScans(dir, 3);
  const auto label_path = [&dir](int frame) {
    return dir.file("sequences/00/labels/" + test::frameName(frame) + ".label");
  };
  std::vector<PanopticLabels> read;
  for (int s = 0; s < 3; ++s) read.push_back(readLabels(label_path(s)));
  auto window = test::openStudio(
      dir.path(), StudioOptions().diskChangeAnswer("theirs").unsavedAnswer("discard"));
  AggregateWindow* aggregate = test::openAggregationFromMenu(*window, 3);
  ASSERT_NE(aggregate, nullptr);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(aggregate));
  QApplication::sendPostedEvents();
  QApplication::processEvents();
  aggregate->view()->renderNow();
  aggregate->setVisibleOnly(false);  // a box through all depths: points of every scan
  aggregate->setCurrentClass(70);    // vegetation
  test::dragAggregateBox(*aggregate, aggregate->view()->rect().adjusted(2, 2, -2, -2));
  const AggregateAnnotation* annotation = aggregate->annotation();
  ASSERT_EQ(annotation->dirtyScans(), (std::vector<std::size_t>{0, 1, 2}));
  const PanopticLabels mine = annotation->document(1).labels();

  // The second writer: scan 1 as read, every fifth point a pole.
  PanopticLabels theirs = read[1];
  for (std::size_t i = 0; i < theirs.size(); i += 5) theirs.set(i, PanopticLabels::compose(80, 0));
  ASSERT_TRUE(writeLabelFile(label_path(1), theirs));
  ASSERT_NE(mine.values(), theirs.values());
  auto saved = aggregate->save();
  ASSERT_TRUE(saved) << saved.message();
  EXPECT_EQ(*saved, 2u);

  const AnnotationDocument& reloaded = annotation->document(1);
  ASSERT_EQ(reloaded.size(), theirs.size());
  for (std::size_t i = 0; i < theirs.size(); ++i) {
    ASSERT_EQ(reloaded.labels().raw(i), theirs.raw(i)) << "point " << i;
  }
  EXPECT_FALSE(reloaded.isDirty());
  EXPECT_EQ(readLabels(label_path(1)).values(), theirs.values()) << "their file untouched";
  for (int s : {0, 2}) {
    const PanopticLabels on_disk = readLabels(label_path(s));
    EXPECT_EQ(on_disk.values(), annotation->document(s).labels().values()) << "scan " << s;
    EXPECT_NE(on_disk.values(), read[s].values()) << "scan " << s << " holds the edits";
  }

  // The main window shares the document: scan 1 shows their labels there, not marked edited.
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  EXPECT_EQ(window->editing()->document()->labels().values(), theirs.values());
  EXPECT_FALSE(window->catalogue()->state(1).edited);

  // Keep theirs is one undo step of the aggregation window.
  ASSERT_TRUE(aggregate->undo());
  EXPECT_EQ(annotation->document(1).labels().values(), mine.values());
  EXPECT_TRUE(window->catalogue()->state(1).edited);
}

}  // namespace
}  // namespace lps

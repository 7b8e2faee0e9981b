// Issue 19, item 14: at start-up the window names the other scans whose autosave journal waits,
// reopens the scan the last session stopped on (with its palette and range-image choices),
// shows no class counts while the recovery question is open, and the review dialogs start in
// the open dataset. QSettings go to a temporary folder per test.

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <filesystem>

#include "model/annotation/EditJournal.h"
#include "tests/widgets/AnnotatorTestSupport.h"
#include "tests/widgets/ModalDialogs.h"
#include "widgets/classes/ClassPanelDock.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

class StudioStartup : public ::testing::Test {
 protected:
  void SetUp() override {
    LPS_REQUIRE_DISPLAY();
    LPS_REQUIRE_SHARED_DATA();
    settings_dir_ = std::make_unique<test::TempDir>();
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                       QString::fromStdString(settings_dir_->path()));
    QSettings().clear();
    test::copyLabelledScans(data_, 3);
  }
  std::unique_ptr<MainWindow> makeWindow(StudioOptions options) {
    auto window = std::make_unique<LpsStudioWindow>(test::studioSchema(), options);
    window->resize(1400, 900);
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    QApplication::setActiveWindow(window.get());
    return window;
  }
  std::string labelPath(int frame) const {
    return data_.file("sequences/00/labels/" + test::frameName(frame) + ".label");
  }
  // Scan 1 edited (road points become sidewalk) and left with its journal, as after a crash.
  void leaveJournalOnScan1() {
    auto window = test::openStudio(data_.path(), StudioOptions());
    QSignalSpy shown(window.get(), &MainWindow::scanShown);
    window->showScan(1);
    ASSERT_TRUE(test::waitForScan(*window, shown, 1));
    AnnotationDocument* doc = window->editing()->document();
    ASSERT_NE(doc, nullptr);
    std::vector<uint32_t> road;
    for (uint32_t i = 0; i < doc->size(); ++i) {
      if (doc->labels().semantic(i) == 40) road.push_back(i);
    }
    ASSERT_GT(road.size(), 1000u);
    ASSERT_TRUE(doc->assignClass(road, 48));
    ASSERT_TRUE(QTest::qWaitFor([&] { return fs::exists(journalPathFor(labelPath(1))); }));
    window->editing()->close(false);  // keeps the journal, as a killed session does
  }

  std::unique_ptr<test::TempDir> settings_dir_;
  test::TempDir data_;
};

TEST_F(StudioStartup, OtherScansJournalsAreNamedAndTheClassPanelWaitsForTheAnswer) {
  leaveJournalOnScan1();
  auto window = makeWindow(StudioOptions().useSettings(false));  // dialogs on: a real question
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  ASSERT_TRUE(window->openPath(QString::fromStdString(data_.path())));
  ASSERT_TRUE(test::waitForScan(*window, shown, 0));
  EXPECT_EQ(window->scansWithJournals(), QStringList{"00/000001"});
  const QString warning = window->studioStatusBar()->warningText();
  EXPECT_TRUE(warning.contains("00/000001") && warning.contains("autosave journal"))
      << warning.toStdString();

  // Scan 1: the recovery question comes up; while it is open the class panel shows no counts
  // (before: the new scan's counts from the file, without the edits about to be recovered).
  QString road_count_during = "not asked";
  bool asked = false;
  bool scan_shown = false;
  test::answerModalDialog<QMessageBox>(
      [&] {
        window->activateWindow();
        QTest::keyClick(window.get(), Qt::Key_Right);
        scan_shown = test::waitForScan(*window, shown, 1);
      },
      [&](QMessageBox* box) {
        if (!box->text().contains("autosave journal")) return false;
        asked = true;
        road_count_during = window->classPanel()->countText(40);
        box->button(QMessageBox::Yes)->click();
        return true;
      });
  ASSERT_TRUE(scan_shown);
  ASSERT_TRUE(asked);
  EXPECT_EQ(road_count_during, QString());
  // Recovered: no road left on scan 1, and the panel now counts the recovered labels.
  const AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  std::size_t sidewalk = 0, road = 0;
  for (std::size_t i = 0; i < doc->size(); ++i) {
    sidewalk += doc->labels().semantic(i) == 48;
    road += doc->labels().semantic(i) == 40;
  }
  EXPECT_EQ(road, 0u);
  EXPECT_EQ(window->classPanel()->countText(40), QString());
  EXPECT_EQ(window->classPanel()->countText(48), QString::number(sidewalk));
  EXPECT_TRUE(window->scansWithJournals().isEmpty()) << "the scan on screen has its own question";
  window->editing()->close(true);
}

TEST_F(StudioStartup, TheLastScanAndTheViewChoicesComeBack) {
  {
    auto window = makeWindow(StudioOptions().errorDialogs(false));
    QSignalSpy shown(window.get(), &MainWindow::scanShown);
    ASSERT_TRUE(window->openPath(QString::fromStdString(data_.path())));
    ASSERT_TRUE(test::waitForScan(*window, shown, 0));
    window->activateWindow();
    QTest::keyClick(window.get(), Qt::Key_Right);
    QTest::keyClick(window.get(), Qt::Key_Right);
    ASSERT_TRUE(test::waitForScan(*window, shown, 2));
    QTest::keyClick(window.get(), Qt::Key_T, Qt::ControlModifier);  // all classes
    QTest::keyClick(window.get(), Qt::Key_W);                       // fit to width
    ASSERT_EQ(window->session()->palette()->mode(), PaletteMode::kAllClasses);
    window->close();
  }
  auto again = makeWindow(StudioOptions().errorDialogs(false));
  EXPECT_EQ(again->session()->palette()->mode(), PaletteMode::kAllClasses);
  EXPECT_EQ(again->rangeView()->scaleMode(), RangeScale::kFitWidth);
  QSignalSpy shown(again.get(), &MainWindow::scanShown);
  ASSERT_TRUE(again->reopenLastScan());
  ASSERT_TRUE(test::waitForScan(*again, shown, 2));
  EXPECT_EQ(QDir(again->datasetFolder()), QDir(QString::fromStdString(data_.path())));
  // Nothing to reopen in a fresh profile.
  QSettings().clear();
  auto fresh = makeWindow(StudioOptions().errorDialogs(false));
  EXPECT_FALSE(fresh->reopenLastScan());
}

// The folder the file dialog of the action whose text starts with `text` opens in (the dialog is
// cancelled); empty when no such action or dialog.
QString dialogFolderOf(MainWindow& window, const QString& text) {
  QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);  // a QFileDialog we can read
  QAction* action = nullptr;
  for (QAction* a : window.findChildren<QAction*>()) {
    if (a->text().startsWith(text)) action = a;
  }
  if (!action) return QString();
  QString started_in;
  test::answerModalDialog<QFileDialog>([action] { action->trigger(); },
                                       [&started_in](QFileDialog* dialog) {
                                         started_in = dialog->directory().absolutePath();
                                         dialog->reject();
                                         return true;
                                       });
  return started_in;
}

TEST_F(StudioStartup, ReviewDialogsStartInTheOpenDataset) {
  auto window = test::openStudio(data_.path(), StudioOptions());
  const QString started_in = dialogFolderOf(*window, "Open &review");  // cancels the review
  ASSERT_FALSE(started_in.isEmpty());
  EXPECT_EQ(started_in, QDir(QString::fromStdString(data_.path())).absolutePath());
  EXPECT_NE(started_in, QDir::currentPath());
}

// The window's own dialogs start by the open dataset too (they started in the working
// directory): output datasets beside it, a scan's predicted labels in its sequence folder.
TEST_F(StudioStartup, SaveExportAndPredictionDialogsStartByTheOpenDataset) {
  auto window = test::openStudio(data_.path(), StudioOptions());
  const QString beside = QDir(QString::fromStdString(data_.path()) + "/..").absolutePath();
  const QString sequence = QDir(QString::fromStdString(data_.file("sequences/00"))).absolutePath();
  ASSERT_NE(beside, QDir::currentPath());
  EXPECT_EQ(dialogFolderOf(*window, "Save labels &to dataset"), beside);
  EXPECT_EQ(dialogFolderOf(*window, "&Export edited scans"), beside);
  EXPECT_EQ(dialogFolderOf(*window, "Open &dataset"), beside);
  EXPECT_EQ(dialogFolderOf(*window, "Load &predicted labels"), sequence);
  EXPECT_EQ(dialogFolderOf(*window, "Open &scan"), sequence);
}

}  // namespace
}  // namespace lps

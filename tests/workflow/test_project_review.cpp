// The project database in the studio window (widgets/workflow/ProjectReview): navigator columns
// and progress, Approve, the read-only banner while a second real process (workflow_probe) holds
// the scan's lock, next scan to do, and a rejected scan's selection on opening.

#include <cstdlib>

#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/ScanLocks.h"
#include "tests/widgets/StudioDatasets.h"
#include "tests/workflow/ChildProcess.h"
#include "tests/workflow/DatasetFiles.h"
#include "widgets/navigator/ScanNavigatorDock.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/workflow/ProjectReview.h"

namespace lps {
namespace {

std::optional<ScanLock> holderOf(const std::string& db_path, const std::string& scan) {
  auto db = ProjectDatabase::open(db_path);
  EXPECT_TRUE(db.isOk()) << db.message();
  auto holder = scanLockHolder(*db, scan);
  EXPECT_TRUE(holder.isOk());
  return holder.isOk() ? *holder : std::nullopt;
}

TEST(ProjectReview, ColumnsApproveReadOnlyBannerAndNextScan) {
  LPS_REQUIRE_DISPLAY();
  ::setenv("LPS_USER", "rita", 1);
  test::TempDir dir;
  test::writeSequence(dir.path(), "00",
                      {{test::cleanScene()}, {test::cleanScene()}, {test::cleanScene()}});
  const std::string db_path = ProjectDatabase::defaultPath(dir.path());
  {
    auto db = ProjectDatabase::open(db_path);
    ASSERT_TRUE(db.isOk()) << db.message();
    ASSERT_TRUE(db->setAssignee("00/000000", std::string("alice"), "lead"));
    ASSERT_TRUE(
        db->setState("00/000000", ReviewState::kInReview, "alice", ProjectRole::kAnnotator));
    ASSERT_TRUE(db->setState("00/000002", ReviewState::kRejected, "rita", ProjectRole::kReviewer));
    ASSERT_TRUE(db->addComment({0, "00/000002", "rita", "pole", 0, {1, 2}, std::nullopt}));
  }
  test::ChildProcess alice(
      {test::binaryPath("tests/workflow/workflow_probe"), "hold", db_path, "00/000001", "alice"});
  ASSERT_EQ(alice.readLine(), "acquired");

  auto window = test::openStudio(dir.path(), StudioOptions());
  ProjectReview* review = ProjectReview::of(window.get());
  ASSERT_NE(review, nullptr);
  ASSERT_TRUE(review->hasDatabase()) << review->lastError().toStdString();
  ScanNavigatorDock* navigator = window->navigator();
  EXPECT_EQ(navigator->reviewText(0), "in review");
  EXPECT_EQ(navigator->assigneeText(0), "alice");
  EXPECT_EQ(navigator->reviewText(1), "to do");
  EXPECT_EQ(navigator->reviewText(2), "rejected");
  EXPECT_EQ(navigator->sequenceProgressText("00"), "approved 0 of 3");
  EXPECT_FALSE(review->isReadOnly());
  auto own = holderOf(db_path, "00/000000");
  ASSERT_TRUE(own);
  EXPECT_EQ(own->owner.user, "rita");
  EXPECT_EQ(own->owner.pid, static_cast<int64_t>(::getpid()));

  ASSERT_TRUE(review->approveCurrent("fine"));
  EXPECT_EQ(navigator->reviewText(0), "approved");
  EXPECT_EQ(navigator->sequenceProgressText("00"), "approved 1 of 3");
  // The navigator's filters: review state, then assignee.
  navigator->setReviewFilter("approved", "");
  EXPECT_FALSE(navigator->isScanHidden(0));
  EXPECT_TRUE(navigator->isScanHidden(1));
  EXPECT_TRUE(navigator->isScanHidden(2));
  navigator->setReviewFilter("", "ALI");
  EXPECT_FALSE(navigator->isScanHidden(0));
  EXPECT_TRUE(navigator->isScanHidden(1));
  navigator->setReviewFilter("", "");
  EXPECT_FALSE(navigator->isScanHidden(1));

  // The scan the other process holds opens read-only, with a banner naming the holder.
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  EXPECT_TRUE(review->isReadOnly());
  EXPECT_NE(review->bannerText().toStdString().find("00/000001 is being edited by alice on " +
                                                    currentIdentity().host + " (pid " +
                                                    std::to_string(alice.pid()) + ")"),
            std::string::npos)
      << review->bannerText().toStdString();
  EXPECT_FALSE(window->saveLabels());
  EXPECT_FALSE(holderOf(db_path, "00/000000"));  // released on leaving it

  // Next scan to do after 00/000001: the rejected 00/000002, its comment's points selected.
  alice.writeLine("release");
  ASSERT_EQ(alice.readLine(), "released");
  ASSERT_TRUE(review->showNext(ReviewWork::kToDo));
  ASSERT_TRUE(test::waitForScan(*window, shown, 2));
  EXPECT_FALSE(review->isReadOnly());
  EXPECT_TRUE(review->bannerText().isEmpty());
  QTRY_COMPARE_WITH_TIMEOUT(window->selection()->selectedPoints(), (std::vector<int32_t>{1, 2}),
                            5000);
  EXPECT_EQ(holderOf(db_path, "00/000002")->owner.user, "rita");
}

TEST(ProjectReview, ViewingWritesNothingAndTheFirstVerdictCreatesTheDatabase) {
  LPS_REQUIRE_DISPLAY();
  ::setenv("LPS_USER", "rita", 1);
  test::TempDir dir;
  test::writeSequence(dir.path(), "00", {{test::cleanScene()}, {test::cleanScene()}});
  const std::string db_path = ProjectDatabase::defaultPath(dir.path());
  auto window = test::openStudio(dir.path(), StudioOptions());
  ProjectReview* review = ProjectReview::of(window.get());
  ASSERT_NE(review, nullptr);
  EXPECT_FALSE(review->hasDatabase());
  EXPECT_FALSE(std::filesystem::exists(db_path));
  EXPECT_TRUE(window->navigator()->reviewText(0).isEmpty());

  ASSERT_TRUE(review->rejectCurrent("wrong ground")) << review->lastError().toStdString();
  EXPECT_TRUE(std::filesystem::exists(db_path));
  EXPECT_EQ(window->navigator()->reviewText(0), "rejected");
  EXPECT_EQ(window->navigator()->reviewText(1), "to do");
  auto db = ProjectDatabase::open(db_path);
  ASSERT_TRUE(db.isOk());
  EXPECT_EQ(db->review("00/000000")->state, ReviewState::kRejected);
  ASSERT_EQ(db->comments("00/000000")->size(), 1u);
  EXPECT_EQ(db->comments("00/000000")->front().text, "wrong ground");
  EXPECT_EQ(db->comments("00/000000")->front().author, "rita");
  EXPECT_EQ(holderOf(db_path, "00/000000")->owner.pid, static_cast<int64_t>(::getpid()));
  // Closing the window releases the lock.
  window.reset();
  EXPECT_FALSE(holderOf(db_path, "00/000000"));
}

}  // namespace
}  // namespace lps

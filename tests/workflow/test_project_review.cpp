// The project database in the studio window (widgets/workflow/ProjectReview): navigator columns,
// progress bars and assigning, Approve, the read-only banner and every edit refused while a
// second real process (workflow_probe) holds the scan's lock, the takeover of a killed holder's
// lock, next scan to do, comments that keep and restore a point selection and a camera, and a
// read-only scan taken with Try again once its holder let go (main and aggregation window).

#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <cstdlib>
#include <set>

#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/ScanLocks.h"
#include "tests/support/ScanFiles.h"
#include "tests/widgets/ModalDialogs.h"
#include "tests/widgets/StudioDatasets.h"
#include "tests/workflow/ChildProcess.h"
#include "tests/workflow/DatasetFiles.h"
#include "tests/workflow/PlantedScans.h"
#include "widgets/assist/GroundLabelling.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/editing/InstancePanelDock.h"
#include "widgets/navigator/ScanNavigatorDock.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/window/StudioStatusBar.h"
#include "widgets/workflow/ProjectReview.h"
#include "widgets/workflow/ScanCommentsDock.h"

namespace lps {
namespace {

// Triggers `action`, whose handler opens a modal text dialog, and answers it with `text` once it
// shows.
void triggerAnsweringTextDialog(QAction* action, const QString& text) {
  test::answerModalDialog<QInputDialog>([action] { action->trigger(); },
                                        [text](QInputDialog* dialog) {
                                          dialog->setTextValue(text);
                                          dialog->accept();
                                          return true;
                                        });
}

// `scans` clean scans of sequence 00 in a temporary folder, the studio's user (LPS_USER) set to
// `user`, and an empty project database beside them unless `with_database` is false.
struct ProjectOnDisk {
  explicit ProjectOnDisk(int scans, const char* user = "rita", bool with_database = true) {
    ::setenv("LPS_USER", user, 1);
    test::writeSequence(dir.path(), "00",
                        std::vector<test::SequenceFrame>(scans, {test::cleanScene()}));
    if (with_database) EXPECT_TRUE(ProjectDatabase::open(db_path).isOk());
  }
  std::string labelPath(int frame) const {
    return dir.path() + "/sequences/00/labels/" + test::frameName(frame) + ".label";
  }

  test::TempDir dir;
  const std::string db_path = ProjectDatabase::defaultPath(dir.path());
};

// A workflow_probe process that takes `scan`'s lock as `user` and holds it until killed (it
// prints "acquired" once it has it).
std::vector<std::string> holdLockCommand(const std::string& db_path, const std::string& scan,
                                         const std::string& user) {
  return {test::binaryPath("tests/workflow/workflow_probe"), "hold", db_path, scan, user};
}

std::optional<ScanLock> holderOf(const std::string& db_path, const std::string& scan) {
  auto db = ProjectDatabase::open(db_path);
  EXPECT_TRUE(db.isOk()) << db.message();
  auto holder = scanLockHolder(*db, scan);
  EXPECT_TRUE(holder.isOk());
  return holder.isOk() ? *holder : std::nullopt;
}

// Readies a box stroke of terrain over the whole aggregation view, through all depths: it
// covers every drawn point of the window's scans.
QRect terrainBoxOverTheWholeView(AggregateWindow& aggregate) {
  QApplication::sendPostedEvents();
  QApplication::processEvents();
  aggregate.view()->renderNow();
  aggregate.setVisibleOnly(false);
  aggregate.setCurrentClass(72);  // terrain
  return QRect(2, 2, aggregate.view()->width() - 4, aggregate.view()->height() - 4);
}

TEST(ProjectReview, ColumnsApproveReadOnlyBannerAndNextScan) {
  LPS_REQUIRE_DISPLAY();
  const ProjectOnDisk project(3);
  const test::TempDir& dir = project.dir;
  const std::string& db_path = project.db_path;
  {
    auto db = ProjectDatabase::open(db_path);
    ASSERT_TRUE(db.isOk()) << db.message();
    ASSERT_TRUE(db->setAssignee("00/000000", std::string("alice"), "lead"));
    ASSERT_TRUE(
        db->setState("00/000000", ReviewState::kInReview, "alice", ProjectRole::kAnnotator));
    ASSERT_TRUE(db->setState("00/000002", ReviewState::kRejected, "rita", ProjectRole::kReviewer));
    ASSERT_TRUE(db->addComment({0, "00/000002", "rita", "pole", 0, {1, 2}, std::nullopt}));
  }
  test::ChildProcess alice(holdLockCommand(db_path, "00/000001", "alice"));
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
  EXPECT_EQ(navigator->sequenceProgressText("00"), "approved 0 of 3, labelled 1");
  EXPECT_FALSE(review->isReadOnly());
  auto own = holderOf(db_path, "00/000000");
  ASSERT_TRUE(own);
  EXPECT_EQ(own->owner.user, "rita");
  EXPECT_EQ(own->owner.pid, static_cast<int64_t>(::getpid()));

  ASSERT_TRUE(review->approveCurrent("fine"));
  EXPECT_EQ(navigator->reviewText(0), "approved");
  EXPECT_EQ(navigator->sequenceProgressText("00"), "approved 1 of 3, labelled 1");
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
  EXPECT_FALSE(window->session()->saveLabels());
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
  const ProjectOnDisk project(2, "rita", /*with_database=*/false);
  const test::TempDir& dir = project.dir;
  const std::string& db_path = project.db_path;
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

void expectCamera(const CameraPose& got, const CameraPose& want) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(got.position[k], want.position[k], 1e-9) << k;
    EXPECT_NEAR(got.focal_point[k], want.focal_point[k], 1e-9) << k;
    EXPECT_NEAR(got.view_up[k], want.view_up[k], 1e-9) << k;
  }
}

bool sameCamera(const CameraPose& a, const CameraPose& b) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(a.position[k] - b.position[k]) > 1e-9 ||
        std::abs(a.focal_point[k] - b.focal_point[k]) > 1e-9) {
      return false;
    }
  }
  return true;
}

TEST(ProjectReview, ReadOnlyScanRefusesEveryEditUntilTheLockIsOurs) {
  LPS_REQUIRE_DISPLAY();
  const ProjectOnDisk project(2);
  const test::TempDir& dir = project.dir;
  const std::string& db_path = project.db_path;
  test::ChildProcess alice(holdLockCommand(db_path, "00/000001", "alice"));
  ASSERT_EQ(alice.readLine(), "acquired");
  // An autosave journal of scan 1 from an earlier session: not replayed while alice holds it.
  const std::string label_path = dir.path() + "/sequences/00/labels/000001.label";
  {
    auto earlier = AnnotationDocument::open(dir.path() + "/sequences/00/velodyne/000001.bin",
                                            label_path, test::studioSchema());
    ASSERT_TRUE(earlier.isOk()) << earlier.message();
    earlier->enableAutosave();
    ASSERT_TRUE(earlier->assignClass({5, 6}, 48));
    ASSERT_TRUE(earlier->flushAutosave());
  }

  auto window = test::openStudio(dir.path(), StudioOptions().recoveryAnswer("recover"));
  ProjectReview* review = ProjectReview::of(window.get());
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  StudioStatusBar* status = window->studioStatusBar();
  status->setWarning({});
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  ASSERT_TRUE(review->isReadOnly());
  AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  const std::vector<uint32_t> before = doc->labels().values();
  EXPECT_NE(before[5], PanopticLabels::compose(48, 0));  // the journal's edit was refused
  EXPECT_TRUE(doc->hasRecoverableJournal());             // and kept for later
  EXPECT_NE(status->warningText().toStdString().find("Read-only: 00/000001"), std::string::npos)
      << status->warningText().toStdString();
  const auto refused = [&](const char* what) {
    EXPECT_EQ(doc->labels().values(), before) << what;
    EXPECT_EQ(doc->revision(), 0u) << what;
    EXPECT_NE(status->warningText().toStdString().find(
                  "Read-only: 00/000001 is being edited by alice on "),
              std::string::npos)
        << what << ": " << status->warningText().toStdString();
    status->setWarning({});
  };
  status->setWarning({});
  // Brush / lasso / box strokes all end in the controller's strokes.
  window->editing()->setCurrentClass(48);  // sidewalk
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {0, 1, 2});
  refused("brush");
  window->editing()->applyToPoints(StrokeMode::kNewInstance, {3, 4});
  refused("new instance stroke");
  // The instance panel's operations.
  const InstanceRef car1{test::kCarId, 1}, car2{test::kCarId, 2};
  emit window->session()->instancePanel()->deleteRequested(car1);
  refused("delete instance");
  emit window->session()->instancePanel()->mergeRequested({car1, car2});
  refused("merge instances");
  emit window->session()->instancePanel()->splitRequested(car1, 0.05f);
  refused("split instance");
  // The ground tool (Assist menu).
  window->editing()->setCurrentClass(72);  // terrain
  EXPECT_FALSE(GroundLabelling::of(window.get())->labelGround());
  refused("label ground");
  EXPECT_FALSE(window->editing()->undo());
  refused("undo");
  EXPECT_FALSE(window->session()->saveLabels());
  refused("save");

  // Released by its holder and shown again: the same stroke edits (it was refused, not invalid).
  alice.writeLine("release");
  ASSERT_EQ(alice.readLine(), "released");
  window->showScan(0);
  ASSERT_TRUE(test::waitForScan(*window, shown, 0));
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  EXPECT_FALSE(review->isReadOnly());
  window->editing()->setCurrentClass(48);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {0, 1, 2});
  ASSERT_NE(window->editing()->document(), nullptr);
  EXPECT_EQ(window->editing()->document()->labels().raw(0), PanopticLabels::compose(48, 0));
  EXPECT_EQ(window->editing()->document()->labels().raw(5), PanopticLabels::compose(48, 0))
      << "the journal is replayed once the lock is ours";
  EXPECT_TRUE(window->editing()->document()->isDirty());
}

TEST(ProjectReview, LockOfAKilledProcessOnThisHostIsTakenOverAtOnce) {
  LPS_REQUIRE_DISPLAY();
  const ProjectOnDisk project(2);
  const test::TempDir& dir = project.dir;
  const std::string& db_path = project.db_path;
  test::ChildProcess alice(holdLockCommand(db_path, "00/000001", "alice"));
  ASSERT_EQ(alice.readLine(), "acquired");
  const pid_t alice_pid = alice.pid();
  alice.kill(SIGKILL);
  ASSERT_EQ(alice.wait(), 128 + SIGKILL);

  auto window = test::openStudio(dir.path(), StudioOptions());
  ProjectReview* review = ProjectReview::of(window.get());
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  // Its heartbeat is seconds old (far inside the 60 s timeout), but its process is gone.
  EXPECT_FALSE(review->isReadOnly());
  EXPECT_TRUE(review->bannerText().isEmpty());
  EXPECT_EQ(window->studioStatusBar()->warningText().toStdString(),
            "took over the lock of 00/000001 from alice on " + currentIdentity().host + " (pid " +
                std::to_string(alice_pid) + ") (its process has ended)");
  EXPECT_EQ(holderOf(db_path, "00/000001")->owner.pid, static_cast<int64_t>(::getpid()));
}

TEST(ProjectReview, CommentsKeepAndRestoreTheSelectionAndTheCamera) {
  LPS_REQUIRE_DISPLAY();
  const ProjectOnDisk project(2);
  const test::TempDir& dir = project.dir;
  const std::string& db_path = project.db_path;
  auto window = test::openStudio(dir.path(), StudioOptions());
  ProjectReview* review = ProjectReview::of(window.get());
  PointCloudView* view = window->cloudView();

  const CameraPose pose{{12.0, -7.0, 9.0}, {1.0, 2.0, -1.0}, {0.0, 0.0, 1.0}};
  window->selection()->selectPoints({3, 4});
  view->setCamera(pose);
  ASSERT_TRUE(review->rejectCurrent("car 2 is a van")) << review->lastError().toStdString();
  {
    auto db = ProjectDatabase::open(db_path);
    ASSERT_TRUE(db.isOk());
    auto comments = db->comments("00/000000");
    ASSERT_EQ(comments->size(), 1u);
    EXPECT_EQ(comments->front().points, (std::vector<uint32_t>{3, 4}));
    ASSERT_TRUE(comments->front().camera);
    expectCamera(*comments->front().camera, pose);
  }
  ScanCommentsDock* dock = review->commentsDock();
  ASSERT_EQ(dock->commentCount(), 1);
  EXPECT_NE(dock->rowText(0).toStdString().find("rita"), std::string::npos);
  EXPECT_NE(dock->rowText(0).toStdString().find("car 2 is a van [2 points, view]"),
            std::string::npos)
      << dock->rowText(0).toStdString();

  // Away and back: the rejected scan opens with its comments, selection and view.
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  EXPECT_EQ(dock->commentCount(), 0);
  window->selection()->selectPoints({});
  view->applyCameraPreset(CameraPreset::kBirdsEye);
  window->showScan(0);
  ASSERT_TRUE(test::waitForScan(*window, shown, 0));
  EXPECT_TRUE(dock->isVisible());
  ASSERT_EQ(dock->commentCount(), 1);
  QTRY_COMPARE_WITH_TIMEOUT(window->selection()->selectedPoints(), (std::vector<int32_t>{3, 4}),
                            5000);
  expectCamera(view->currentCamera(), pose);

  // Another view and selection, then a click on the comment brings both back.
  window->selection()->selectPoints({9});
  view->applyCameraPreset(CameraPreset::kBirdsEye);
  ASSERT_FALSE(sameCamera(view->currentCamera(), pose));
  auto* list = dock->findChild<QListWidget*>();
  ASSERT_NE(list, nullptr);
  QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier,
                    list->visualItemRect(list->item(0)).center());
  QTRY_COMPARE_WITH_TIMEOUT(window->selection()->selectedPoints(), (std::vector<int32_t>{3, 4}),
                            5000);
  QTRY_VERIFY_WITH_TIMEOUT(sameCamera(view->currentCamera(), pose), 5000);
  expectCamera(view->currentCamera(), pose);

  // A plain comment keeps the selection and view too, and leaves the state alone.
  const CameraPose other{{-3.0, 4.0, 20.0}, {0.5, 0.5, 0.0}, {0.0, 0.0, 1.0}};
  window->selection()->selectPoints({7});
  view->setCamera(other);
  ASSERT_TRUE(review->commentCurrent("also the pole"));
  EXPECT_EQ(dock->commentCount(), 2);
  auto db = ProjectDatabase::open(db_path);
  ASSERT_TRUE(db.isOk());
  EXPECT_EQ(db->review("00/000000")->state, ReviewState::kRejected);
  auto comments = db->comments("00/000000");
  ASSERT_EQ(comments->size(), 2u);
  EXPECT_EQ(comments->back().text, "also the pole");
  EXPECT_EQ(comments->back().author, "rita");
  EXPECT_EQ(comments->back().points, (std::vector<uint32_t>{7}));
  ASSERT_TRUE(comments->back().camera);
  expectCamera(*comments->back().camera, other);
}

TEST(ProjectReview, NavigatorAssignsSelectedScansAndShowsProgressBars) {
  LPS_REQUIRE_DISPLAY();
  const ProjectOnDisk project(3, "lead", /*with_database=*/false);
  const test::TempDir& dir = project.dir;
  const std::string& db_path = project.db_path;
  auto window = test::openStudio(dir.path(), StudioOptions());
  ProjectReview* review = ProjectReview::of(window.get());
  ScanNavigatorDock* navigator = window->navigator();

  // The context menu's action, its name dialog answered once it shows.
  navigator->selectScans({0, 2});
  EXPECT_EQ(navigator->selectedScans(), (std::vector<std::size_t>{0, 2}));
  auto* assign = navigator->findChild<QAction*>("AssignScansAction");
  ASSERT_NE(assign, nullptr);
  triggerAnsweringTextDialog(assign, "bob");
  EXPECT_EQ(navigator->assigneeText(0), "bob");
  EXPECT_EQ(navigator->assigneeText(1), "");
  EXPECT_EQ(navigator->assigneeText(2), "bob");
  ASSERT_TRUE(review->setReviewerOf({1}, "rita"));
  EXPECT_EQ(navigator->reviewerText(1), "rita");
  {
    auto db = ProjectDatabase::open(db_path);  // assigning created it
    ASSERT_TRUE(db.isOk());
    EXPECT_EQ(db->review("00/000000")->assignee, std::optional<std::string>("bob"));
    EXPECT_FALSE(db->review("00/000001")->assignee);
    EXPECT_EQ(db->review("00/000001")->reviewer, std::optional<std::string>("rita"));
    EXPECT_EQ(db->review("00/000002")->assignee, std::optional<std::string>("bob"));
    // Another process labels scan 1 meanwhile.
    ASSERT_TRUE(db->setState("00/000001", ReviewState::kLabelled, "bob", ProjectRole::kAnnotator));
  }
  navigator->setReviewFilter("", "bob");
  EXPECT_FALSE(navigator->isScanHidden(0));
  EXPECT_TRUE(navigator->isScanHidden(1));
  navigator->setReviewFilter("", "");

  const QProgressBar* bar = navigator->sequenceProgressBar("00");
  ASSERT_NE(bar, nullptr);
  EXPECT_EQ(bar->maximum(), 3);
  EXPECT_EQ(bar->value(), 0);
  ASSERT_TRUE(review->approveCurrent(""));
  EXPECT_EQ(bar->value(), 1);
  EXPECT_EQ(navigator->sequenceProgressText("00"), "approved 1 of 3, labelled 2");
  EXPECT_EQ(navigator->reviewText(1), "labelled");
}

// Review -> Mark scan as (the annotator's states) and Review -> Your name...: the states are set
// as annotator (an approved scan refuses them), and a new name takes the scan on screen's lock
// and signs what follows.
TEST(ProjectReview, AnnotatorMarksTheScanAndSetsTheirName) {
  LPS_REQUIRE_DISPLAY();
  const ProjectOnDisk project(2);
  const test::TempDir& dir = project.dir;
  const std::string& db_path = project.db_path;
  auto window = test::openStudio(dir.path(), StudioOptions());
  ProjectReview* review = ProjectReview::of(window.get());
  ASSERT_TRUE(review->markCurrent(ReviewState::kInProgress)) << review->lastError().toStdString();
  ASSERT_TRUE(review->markCurrent(ReviewState::kInReview)) << review->lastError().toStdString();
  EXPECT_EQ(window->navigator()->reviewText(0), "in review");
  {
    auto db = ProjectDatabase::open(db_path);
    ASSERT_TRUE(db.isOk());
    EXPECT_EQ(db->review("00/000000")->state, ReviewState::kInReview);
    auto events = db->events("00/000000");
    ASSERT_EQ(events->size(), 2u);
    EXPECT_EQ(events->back().user, "rita");
    EXPECT_EQ(events->back().detail, "in_progress -> in_review");
  }
  ASSERT_TRUE(review->approveCurrent(""));
  EXPECT_FALSE(review->markCurrent(ReviewState::kLabelled));
  EXPECT_NE(review->lastError().toStdString().find("approved"), std::string::npos)
      << review->lastError().toStdString();
  EXPECT_EQ(window->navigator()->reviewText(0), "approved");

  // The menu's dialog answered with a name: the lock of the scan on screen is bob's now.
  auto* name = window->findChild<QAction*>("ReviewUserNameAction");
  ASSERT_NE(name, nullptr);
  triggerAnsweringTextDialog(name, "bob");
  EXPECT_EQ(review->userName(), "bob");
  EXPECT_FALSE(review->isReadOnly());
  auto holder = holderOf(db_path, "00/000000");
  ASSERT_TRUE(holder);
  EXPECT_EQ(holder->owner.user, "bob");
  EXPECT_EQ(holder->owner.pid, static_cast<int64_t>(::getpid()));
  ASSERT_TRUE(review->commentCurrent("checked"));
  auto db = ProjectDatabase::open(db_path);
  ASSERT_TRUE(db.isOk());
  EXPECT_EQ(db->comments("00/000000")->back().author, "bob");
}

// The aggregation window (Ctrl+Shift+A) over scans 0-2 while a second real process (alice)
// holds scan 1: the window takes the other two scans' locks under the main window's identity
// (scan 0, which the main window holds, without a deadlock), names scan 1 and alice as
// read-only, a box over every drawn point edits and saves scans 0 and 2 only (scan 1's file
// keeps its bytes), and closing it gives back its locks but not the main window's.
TEST(ProjectReview, AggregationWindowLeavesAScanAnotherProcessHoldsAlone) {
  LPS_REQUIRE_DISPLAY();
  const ProjectOnDisk project(3);
  const test::TempDir& dir = project.dir;
  const std::string& db_path = project.db_path;
  const auto label_path = [&project](int frame) { return project.labelPath(frame); };
  const std::string held_bytes = test::readWholeFileForTest(label_path(1));
  test::ChildProcess alice(holdLockCommand(db_path, "00/000001", "alice"));
  ASSERT_EQ(alice.readLine(), "acquired");

  auto window = test::openStudio(dir.path(), StudioOptions());
  AggregateWindow* aggregate = test::openAggregationFromMenu(*window, 3);
  ASSERT_NE(aggregate, nullptr);
  ASSERT_EQ(aggregate->aggregate()->scanCount(), 3u);
  const std::string alice_name =
      "alice on " + currentIdentity().host + " (pid " + std::to_string(alice.pid()) + ")";
  EXPECT_NE(aggregate->readOnlyText().toStdString().find("00/000001 (held by " + alice_name + ")"),
            std::string::npos)
      << aggregate->readOnlyText().toStdString();
  EXPECT_EQ(aggregate->lockedScans(), (std::vector<std::string>{"00/000000", "00/000002"}));
  for (const char* scan : {"00/000000", "00/000002"}) {
    auto holder = holderOf(db_path, scan);
    EXPECT_TRUE(holder) << scan;
    if (!holder) continue;
    EXPECT_EQ(holder->owner.user, "rita") << scan;
    EXPECT_EQ(holder->owner.pid, static_cast<int64_t>(::getpid())) << scan;
  }
  EXPECT_EQ(holderOf(db_path, "00/000001")->owner.user, "alice");

  // A box over the whole view, through all depths: every drawn point of the three scans.
  const QRect box = terrainBoxOverTheWholeView(*aggregate);
  const auto drawn = aggregate->displayPointsInBox(QRectF(box.topLeft(), box.bottomRight()));
  const auto under = aggregate->aggregate()->splitByScan(aggregate->displaySubset().expand(drawn));
  for (std::size_t s = 0; s < 3; ++s) ASSERT_FALSE(under[s].empty()) << "scan " << s;
  EXPECT_EQ(aggregate->preview(drawn).scans, 2u) << "the stroke counts the held scan out";
  QSignalSpy edited(aggregate, &AggregateWindow::edited);
  test::dragAggregateBox(*aggregate, box);
  ASSERT_EQ(edited.count(), 1) << aggregate->statusLabel()->text().toStdString();
  auto saved = aggregate->save();
  ASSERT_TRUE(saved) << saved.message();
  EXPECT_EQ(*saved, 2u);

  EXPECT_EQ(test::readWholeFileForTest(label_path(1)), held_bytes) << "alice's scan was written";
  const test::PlantedScan original = test::cleanScene();
  for (int s : {0, 2}) {
    auto on_disk = readLabelFile(label_path(s));
    ASSERT_TRUE(on_disk) << on_disk.message();
    const std::set<uint32_t> covered(under[s].begin(), under[s].end());
    for (uint32_t i = 0; i < on_disk->size(); ++i) {
      ASSERT_EQ(on_disk->raw(i),
                covered.count(i) ? PanopticLabels::compose(72, 0) : original.labels.raw(i))
          << "scan " << s << " point " << i;
    }
  }

  // Closed: its locks go; the main window's scan 0 stays locked until the main window leaves it.
  aggregate->close();
  QTRY_VERIFY_WITH_TIMEOUT(!holderOf(db_path, "00/000002"), 5000);
  ASSERT_TRUE(holderOf(db_path, "00/000000"));
  EXPECT_EQ(holderOf(db_path, "00/000000")->owner.pid, static_cast<int64_t>(::getpid()));
  EXPECT_EQ(holderOf(db_path, "00/000001")->owner.user, "alice");
  window.reset();
  EXPECT_FALSE(holderOf(db_path, "00/000000"));
}

// Two real lps-studio processes: the built application (as alice) shows scan 1 and holds it;
// this window (rita) opens it read-only, naming that process; after a SIGKILL of the
// application the lock is taken over at once.
TEST(ProjectReview, TwoStudioProcessesShareADatasetAndAKilledOnesLockIsTakenOver) {
  LPS_REQUIRE_DISPLAY();
  const ProjectOnDisk project(2);
  const test::TempDir& dir = project.dir;
  const std::string& db_path = project.db_path;
  // The application keeps its settings in the temporary folder, not the user's.
  ::setenv("XDG_CONFIG_HOME", dir.file("config").c_str(), 1);
  ::setenv("LPS_USER", "alice", 1);
  test::ChildProcess studio({test::binaryPath("app/lps-studio"), dir.path(), "--scan", "1"});
  ::setenv("LPS_USER", "rita", 1);
  ASSERT_TRUE(studio.started());
  QTRY_VERIFY_WITH_TIMEOUT(holderOf(db_path, "00/000001").has_value(), 120000);
  EXPECT_EQ(holderOf(db_path, "00/000001")->owner.user, "alice");
  EXPECT_EQ(holderOf(db_path, "00/000001")->owner.pid, static_cast<int64_t>(studio.pid()));

  auto window = test::openStudio(dir.path(), StudioOptions());
  ProjectReview* review = ProjectReview::of(window.get());
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  EXPECT_TRUE(review->isReadOnly());
  const std::string alice =
      "alice on " + currentIdentity().host + " (pid " + std::to_string(studio.pid()) + ")";
  EXPECT_NE(review->bannerText().toStdString().find("00/000001 is being edited by " + alice),
            std::string::npos)
      << review->bannerText().toStdString();
  window->editing()->setCurrentClass(48);
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {0});
  EXPECT_FALSE(window->editing()->document()->isDirty());

  studio.kill(SIGKILL);
  ASSERT_EQ(studio.wait(), 128 + SIGKILL);
  window->showScan(0);
  ASSERT_TRUE(test::waitForScan(*window, shown, 0));
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  EXPECT_FALSE(review->isReadOnly());
  EXPECT_EQ(window->studioStatusBar()->warningText().toStdString(),
            "took over the lock of 00/000001 from " + alice + " (its process has ended)");
  EXPECT_EQ(holderOf(db_path, "00/000001")->owner.user, "rita");
}

// A scan opened read-only because a second real process (alice) holds it: while she holds it
// Try again changes nothing; once she has saved it and let go, the heartbeat (made fast here)
// tells this window it is free, Try again takes the lock without reopening the scan, which then
// shows the labels she saved, and editing and saving are on.
TEST(ProjectReview, TryAgainTakesAReadOnlyScanOnceItsHolderLetsGo) {
  LPS_REQUIRE_DISPLAY();
  const ProjectOnDisk project(2);
  const test::TempDir& dir = project.dir;
  const std::string& db_path = project.db_path;
  const std::string label_path = dir.path() + "/sequences/00/labels/000001.label";
  test::ChildProcess alice(holdLockCommand(db_path, "00/000001", "alice"));
  ASSERT_EQ(alice.readLine(), "acquired");

  auto window = test::openStudio(dir.path(), StudioOptions());
  ProjectReview* review = ProjectReview::of(window.get());
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  window->showScan(1);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  ASSERT_TRUE(review->isReadOnly());
  review->setHeartbeatIntervalMs(20);
  ASSERT_NE(review->retryAction(), nullptr);
  EXPECT_FALSE(review->retryLock()) << "alice still holds it";
  EXPECT_TRUE(review->isReadOnly());
  EXPECT_FALSE(review->lockIsFree());
  EXPECT_EQ(holderOf(db_path, "00/000001")->owner.user, "alice");

  // alice saves her labels (every fourth point vegetation), then lets go.
  auto read = readLabelFile(label_path);
  ASSERT_TRUE(read) << read.message();
  PanopticLabels theirs = *read;
  for (std::size_t i = 0; i < theirs.size(); i += 4) theirs.set(i, PanopticLabels::compose(70, 0));
  ASSERT_TRUE(writeLabelFile(label_path, theirs));
  alice.writeLine("release");
  ASSERT_EQ(alice.readLine(), "released");
  QTRY_VERIFY_WITH_TIMEOUT(review->lockIsFree(), 10000);
  EXPECT_NE(review->bannerText().toStdString().find("It is free now: Try again"), std::string::npos)
      << review->bannerText().toStdString();
  EXPECT_TRUE(review->isReadOnly()) << "taken only when asked";

  review->retryAction()->trigger();
  EXPECT_FALSE(review->isReadOnly());
  EXPECT_TRUE(review->bannerText().isEmpty());
  auto holder = holderOf(db_path, "00/000001");
  ASSERT_TRUE(holder);
  EXPECT_EQ(holder->owner.user, "rita");
  EXPECT_EQ(holder->owner.pid, static_cast<int64_t>(::getpid()));
  AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  ASSERT_EQ(doc->size(), theirs.size());
  for (std::size_t i = 0; i < theirs.size(); ++i) {
    ASSERT_EQ(doc->labels().raw(i), theirs.raw(i)) << "point " << i;
  }
  EXPECT_FALSE(doc->isDirty());

  window->editing()->setCurrentClass(48);  // sidewalk
  window->editing()->applyToPoints(StrokeMode::kAssignClass, {1, 2});
  EXPECT_TRUE(doc->isDirty());
  ASSERT_TRUE(window->session()->saveLabels());
  auto saved = readLabelFile(label_path);
  ASSERT_TRUE(saved) << saved.message();
  for (std::size_t i = 0; i < theirs.size(); ++i) {
    ASSERT_EQ(saved->raw(i), i == 1 || i == 2 ? PanopticLabels::compose(48, 0) : theirs.raw(i))
        << "point " << i;
  }
}

// The aggregation window's Try again: alice (a second real process, on another host as far as
// her lock says, so her pid is not checked) holds scan 1, which the window opens read-only; she
// saves it and her process dies. Her lock counts as held until it goes stale (the timeout made
// zero here instead of waiting a minute); the heartbeat then tells the window, Try again takes
// it over, scan 1 shows the labels she saved, and a box over every drawn point edits and saves
// all three scans.
TEST(ProjectReview, AggregationWindowTakesAScanWhoseHolderWentSilentOnTryAgain) {
  LPS_REQUIRE_DISPLAY();
  const ProjectOnDisk project(3);
  const test::TempDir& dir = project.dir;
  const std::string& db_path = project.db_path;
  const auto label_path = [&project](int frame) { return project.labelPath(frame); };
  test::ChildProcess alice({test::binaryPath("tests/workflow/workflow_probe"), "hold", db_path,
                            "00/000001", "alice", "host-elsewhere"});
  ASSERT_EQ(alice.readLine(), "acquired");

  auto window = test::openStudio(dir.path(), StudioOptions());
  AggregateWindow* aggregate = test::openAggregationFromMenu(*window, 3);
  ASSERT_NE(aggregate, nullptr);
  ASSERT_EQ(aggregate->lockedScans(), (std::vector<std::string>{"00/000000", "00/000002"}));
  EXPECT_NE(aggregate->readOnlyText().toStdString().find("00/000001 (held by alice on "
                                                         "host-elsewhere"),
            std::string::npos)
      << aggregate->readOnlyText().toStdString();
  aggregate->setHeartbeatIntervalMs(20);
  EXPECT_EQ(aggregate->retryLocks(), 0u) << "alice is alive";

  auto read = readLabelFile(label_path(1));
  ASSERT_TRUE(read) << read.message();
  PanopticLabels theirs = *read;
  for (std::size_t i = 0; i < theirs.size(); i += 4) theirs.set(i, PanopticLabels::compose(70, 0));
  ASSERT_TRUE(writeLabelFile(label_path(1), theirs));
  alice.kill(SIGKILL);
  ASSERT_EQ(alice.wait(), 128 + SIGKILL);
  EXPECT_EQ(aggregate->retryLocks(), 0u) << "another host's lock waits for the timeout";
  EXPECT_FALSE(aggregate->readOnlyText().contains("Free now"));

  ProjectReview::of(window.get())->setStaleAfterMs(0);  // the minute has passed
  QTRY_VERIFY_WITH_TIMEOUT(aggregate->readOnlyText().contains("Free now: 00/000001"), 10000);
  aggregate->retryLocksAction()->trigger();
  EXPECT_EQ(aggregate->lockedScans(),
            (std::vector<std::string>{"00/000000", "00/000001", "00/000002"}));
  EXPECT_TRUE(aggregate->readOnlyText().isEmpty());
  EXPECT_NE(aggregate->statusLabel()->text().toStdString().find(
                "took over the lock of 00/000001 from alice on host-elsewhere"),
            std::string::npos)
      << aggregate->statusLabel()->text().toStdString();
  EXPECT_EQ(holderOf(db_path, "00/000001")->owner.user, "rita");
  const AnnotationDocument& held_before = aggregate->annotation()->document(1);
  ASSERT_EQ(held_before.size(), theirs.size());
  for (std::size_t i = 0; i < theirs.size(); ++i) {
    ASSERT_EQ(held_before.labels().raw(i), theirs.raw(i)) << "point " << i;
  }

  const QRect box = terrainBoxOverTheWholeView(*aggregate);
  const auto drawn = aggregate->displayPointsInBox(QRectF(box.topLeft(), box.bottomRight()));
  const auto under = aggregate->aggregate()->splitByScan(aggregate->displaySubset().expand(drawn));
  for (std::size_t s = 0; s < 3; ++s) ASSERT_FALSE(under[s].empty()) << "scan " << s;
  EXPECT_EQ(aggregate->preview(drawn).scans, 3u);
  test::dragAggregateBox(*aggregate, box);
  auto saved = aggregate->save();
  ASSERT_TRUE(saved) << saved.message();
  EXPECT_EQ(*saved, 3u);
  auto on_disk = readLabelFile(label_path(1));
  ASSERT_TRUE(on_disk) << on_disk.message();
  const std::set<uint32_t> covered(under[1].begin(), under[1].end());
  for (uint32_t i = 0; i < on_disk->size(); ++i) {
    ASSERT_EQ(on_disk->raw(i), covered.count(i) ? PanopticLabels::compose(72, 0) : theirs.raw(i))
        << "point " << i;
  }
}

}  // namespace
}  // namespace lps

// "Carry labels from the previous scan" in the lps-studio window (run under xvfb-run): on a
// hand-made two-scan sequence with a known motion, Ctrl+Shift+C gives the unlabelled points of
// the second scan exactly the labels of a brute-force neighbour vote after that motion (by
// poses.txt, and close to it by ICP without it), leaves the annotator's own labels and moving
// objects alone, and is one undo step; on the real run, frames 0 -> 1 agree with the ground
// truth as `lps propagate` does.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <QApplication>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "model/annotation/MovingClasses.h"
#include "model/assist/LabelCarryOver.h"
#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "model/io/SemanticKittiDataset.h"
#include "tests/support/TestData.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/assist/LabelCarrying.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

struct LabelledPoints {
  std::vector<Eigen::Vector3d> world;
  std::vector<uint32_t> labels;
  void add(const Eigen::Vector3d& p, uint32_t label) {
    world.push_back(p);
    labels.push_back(label);
  }
};

// A street in world coordinates sampled with spacing `step` from `offset`: road (y < 0) and
// sidewalk (y > 0) on the ground, a building face, a parked car (instance 5) and a moving car
// at `moving_x` (it drove on between the scans).
LabelledPoints street(double step, double offset, double moving_x) {
  LabelledPoints s;
  for (double x = -25 + offset; x < 25; x += step) {
    for (double y = -12 + offset; y < 12; y += step) {
      if (std::hypot(x, y) < 4) continue;
      s.add({x, y, -1.73 + (y > 0 ? 0.15 : 0.0)}, y > 0 ? 48u : 40u);
    }
    for (double z = -1.5 + offset; z < 4; z += step) s.add({x, 12.5, z}, 50u);
  }
  // A second building face and poles at uneven spacing pin the motion along the street.
  for (double y = -12 + offset; y < 12.5; y += step) {
    for (double z = -1.5 + offset; z < 4; z += step) s.add({-25.5, y, z}, 50u);
  }
  for (double x : {-17.0, -8.5, 1.5, 14.0, 19.0}) {
    for (double z = -1.6 + offset / 4; z < 2; z += step / 3) s.add({x, 10.0, z}, 80u);
  }
  auto box = [&](double x0, double y0, uint32_t label) {
    for (double x = x0 + offset / 4; x < x0 + 4; x += step / 3) {
      for (double z = -1.6 + offset / 4; z < -0.2; z += step / 3) {
        s.add({x, y0, z}, label);
        s.add({x, y0 + 1.8, z}, label);
      }
    }
  };
  box(6, 3, PanopticLabels::compose(10, 5));           // parked car on the sidewalk
  box(moving_x, -6, PanopticLabels::compose(252, 7));  // moving car on the road
  return s;
}

// Writes the points (world) as a scan seen from `lidar_to_world`.
void writeScan(const std::string& path, const LabelledPoints& s,
               const Eigen::Isometry3d& lidar_to_world) {
  std::vector<LidarPoint> points;
  for (const Eigen::Vector3d& w : s.world) {
    const Eigen::Vector3d p = lidar_to_world.inverse() * w;
    points.push_back({float(p.x()), float(p.y()), float(p.z()), 0.3f});
  }
  ASSERT_TRUE(writeFileAtomically(path, points.data(), points.size() * sizeof(LidarPoint)));
}

void writePose(std::ofstream& out, const Eigen::Isometry3d& pose) {
  const Eigen::Matrix4d m = pose.matrix();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) out << m(r, c) << (r == 2 && c == 3 ? "\n" : " ");
  }
}

struct HandMadeSequence {
  test::TempDir dir;
  LabelledPoints source = street(0.5, 0.0, -10);
  LabelledPoints target = street(0.5, 0.23, -7);  // other samples; the moving car moved 3 m
  Eigen::Isometry3d motion = Eigen::Translation3d(1.2, 0.1, 0.0) *
                             Eigen::AngleAxisd(3.0 * M_PI / 180, Eigen::Vector3d::UnitZ());
  PanopticLabels annotated;  // the second scan's labels before the carry

  explicit HandMadeSequence(bool with_poses) {
    const std::string seq = dir.file("sequences/00");
    fs::create_directories(seq + "/velodyne");
    fs::create_directories(seq + "/labels");
    writeScan(seq + "/velodyne/000000.bin", source, Eigen::Isometry3d::Identity());
    writeScan(seq + "/velodyne/000001.bin", target, motion);
    EXPECT_TRUE(writeLabelFile(seq + "/labels/000000.label", PanopticLabels(source.labels)));
    // The annotator already labelled a strip of the second scan as terrain.
    annotated = PanopticLabels(target.world.size());
    for (std::size_t i = 0; i < target.world.size(); ++i) {
      if (target.world[i].x() > 20) annotated.set(i, 72, 0);
    }
    EXPECT_TRUE(writeLabelFile(seq + "/labels/000001.label", annotated));
    if (with_poses) {
      std::ofstream poses(seq + "/poses.txt");
      writePose(poses, Eigen::Isometry3d::Identity());
      writePose(poses, motion);
    }
  }

  // Independently, by brute force in world coordinates: a target point within reach of a source
  // point (1 m + 0.02 m per metre of its range) takes the label with the largest sum of
  // 1 / (d^2 + 1e-4) over its 15 nearest source points within reach, heights counting 3 times
  // (the carry-over's defaults), moving-car points not voting; nothing when the nearest is a
  // moving car. The annotator's labels stay.
  // `replacing`: the annotator's labels are replaced where something is carried.
  std::vector<uint32_t> expected(bool replacing = false) const {
    std::vector<uint32_t> out = annotated.values();
    const Eigen::Vector3d stretch(1, 1, 3);
    for (std::size_t i = 0; i < target.world.size(); ++i) {
      if (annotated.raw(i) != 0 && !replacing) continue;
      const double reach = 1.0 + 0.02 * (motion.inverse() * target.world[i]).norm();
      std::vector<std::pair<double, std::size_t>> plain, stretched;
      for (std::size_t j = 0; j < source.world.size(); ++j) {
        const Eigen::Vector3d d = source.world[j] - target.world[i];
        plain.push_back({d.norm(), j});
        stretched.push_back({d.cwiseProduct(stretch).squaredNorm(), j});
      }
      const auto nearest = *std::min_element(plain.begin(), plain.end());
      const auto moving = [&](std::size_t j) { return isMovingClass(source.labels[j] & 0xffff); };
      if (nearest.first >= reach || moving(nearest.second)) continue;  // left as it was
      std::partial_sort(stretched.begin(), stretched.begin() + 15, stretched.end());
      std::map<uint32_t, double> votes;
      for (int n = 0; n < 15 && stretched[n].first < reach * reach; ++n) {
        if (!moving(stretched[n].second)) {
          votes[source.labels[stretched[n].second]] += 1.0 / (stretched[n].first + 1e-4);
        }
      }
      out[i] = source.labels[nearest.second];
      double most = 0;
      for (const auto& [label, v] : votes) {
        if (v > most) most = v, out[i] = label;
      }
    }
    return out;
  }
};

std::unique_ptr<MainWindow> openSecondScan(const std::string& root) {
  auto window = std::make_unique<LpsStudioWindow>(
      test::studioSchema(), StudioOptions().useSettings(false).errorDialogs(false));
  window->resize(1200, 800);
  window->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  QApplication::setActiveWindow(window.get());
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  EXPECT_TRUE(window->openPath(QString::fromStdString(root), 1));
  EXPECT_TRUE(test::waitForScan(*window, shown, 1));
  EXPECT_TRUE(QTest::qWaitFor([&] { return window->editing()->document() != nullptr; }, 30000));
  return window;
}

// Presses Ctrl+Shift+C and waits for the carry; false when it did not apply.
bool carryByKey(MainWindow& window) {
  LabelCarrying* tool = LabelCarrying::of(&window);
  if (!tool) return false;
  QSignalSpy finished(tool, &LabelCarrying::finished);
  QTest::keyClick(&window, Qt::Key_C, Qt::ControlModifier | Qt::ShiftModifier);
  if (!finished.wait(60000) && finished.isEmpty()) return false;
  return finished.first().at(0).toBool();
}

TEST(LabelCarryingWindow, CtrlShiftCCarriesTheBruteForceVoteByPosesInOneUndoStep) {
  LPS_REQUIRE_DISPLAY();
  HandMadeSequence sequence(true);
  auto window = openSecondScan(sequence.dir.path());
  AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  ASSERT_EQ(doc->size(), sequence.target.world.size());
  ASSERT_EQ(doc->labels(), sequence.annotated);

  ASSERT_TRUE(carryByKey(*window));
  const std::vector<uint32_t> expected = sequence.expected();
  std::size_t carried = 0, moving = 0, uncarried = 0;
  for (std::size_t i = 0; i < doc->size(); ++i) {
    ASSERT_EQ(doc->labels().raw(i), expected[i]) << "point " << i;
    carried += expected[i] != sequence.annotated.raw(i);
    moving += (sequence.target.labels[i] & 0xffff) == 252;
    uncarried += expected[i] == 0;
  }
  EXPECT_GT(carried, doc->size() / 2);
  EXPECT_GE(uncarried, moving / 2);  // the moving car's points got nothing
  const QString message = window->studioStatusBar()->currentMessage();
  EXPECT_TRUE(message.contains("(poses)")) << message.toStdString();
  EXPECT_TRUE(message.contains(QLocale().toString(qulonglong(carried)))) << message.toStdString();
  EXPECT_EQ(doc->undoName(), "Carry labels from 00/000000");

  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(doc->labels(), sequence.annotated);  // exactly as before
  EXPECT_FALSE(doc->canUndo());                  // one step
}

TEST(LabelCarryingWindow, TheReplacingActionOverwritesTheAnnotatorsLabels) {
  LPS_REQUIRE_DISPLAY();
  HandMadeSequence sequence(true);
  auto window = openSecondScan(sequence.dir.path());
  AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  LabelCarrying* tool = LabelCarrying::of(window.get());
  ASSERT_NE(tool, nullptr);
  QSignalSpy finished(tool, &LabelCarrying::finished);
  tool->replaceAction()->trigger();
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
  ASSERT_TRUE(finished.first().at(0).toBool());
  const std::vector<uint32_t> expected = sequence.expected(true);
  std::size_t replaced = 0;
  for (std::size_t i = 0; i < doc->size(); ++i) {
    ASSERT_EQ(doc->labels().raw(i), expected[i]) << "point " << i;
    replaced += sequence.annotated.raw(i) != 0 && expected[i] != sequence.annotated.raw(i);
  }
  EXPECT_GT(replaced, 100u);
  ASSERT_TRUE(doc->undo());
  EXPECT_EQ(doc->labels(), sequence.annotated);
}

TEST(LabelCarryingWindow, WithoutPosesItRegistersByIcp) {
  LPS_REQUIRE_DISPLAY();
  HandMadeSequence sequence(false);
  auto window = openSecondScan(sequence.dir.path());
  AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  ASSERT_TRUE(carryByKey(*window));
  EXPECT_TRUE(window->studioStatusBar()->currentMessage().contains("ICP"));
  const std::vector<uint32_t> expected = sequence.expected();
  std::size_t same = 0;
  for (std::size_t i = 0; i < doc->size(); ++i) same += doc->labels().raw(i) == expected[i];
  // ICP lands within centimetres of the motion, which moves only points on the knife edge of a
  // label border (the samples of the two scans are 0.23 m apart).
  EXPECT_GT(double(same) / doc->size(), 0.98);
  for (std::size_t i = 0; i < doc->size(); ++i) {
    if (sequence.annotated.raw(i) != 0) {
      ASSERT_EQ(doc->labels().raw(i), sequence.annotated.raw(i)) << "point " << i;
    }
  }
}

TEST(LabelCarryingWindow, TheFirstScanHasNothingToCarry) {
  LPS_REQUIRE_DISPLAY();
  HandMadeSequence sequence(true);
  auto window = std::make_unique<LpsStudioWindow>(
      test::studioSchema(), StudioOptions().useSettings(false).errorDialogs(false));
  window->show();
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  ASSERT_TRUE(window->openPath(QString::fromStdString(sequence.dir.path()), 0));
  ASSERT_TRUE(test::waitForScan(*window, shown, 0));
  ASSERT_TRUE(QTest::qWaitFor([&] { return window->editing()->document() != nullptr; }, 30000));
  EXPECT_FALSE(LabelCarrying::of(window.get())->carryFromPrevious());
  EXPECT_TRUE(window->studioStatusBar()->warningText().contains("first scan"));
}

// The real run: 000000's ground truth carried onto an unlabelled copy of 000001 agrees with
// 000001's ground truth as `lps propagate` reports (97.8%), and equals the library's carry.
TEST(LabelCarryingWindow, RealRunFrameZeroToOneAgreesWithTheGroundTruth) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  const std::string run = test::sharedData("semantickitti_seq00_run/sequences/00");
  test::TempDir dir;
  const std::string seq = dir.file("sequences/00");
  fs::create_directories(seq + "/velodyne");
  fs::create_directories(seq + "/labels");
  for (const char* f : {"velodyne/000000.pcd", "velodyne/000001.pcd", "labels/000000.label",
                        "poses.txt", "calib.txt"}) {
    fs::copy_file(run + "/" + f, seq + "/" + f);
  }
  auto window = openSecondScan(dir.path());
  AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  ASSERT_TRUE(carryByKey(*window));

  auto truth = readLabelFile(run + "/labels/000001.label", doc->size());
  ASSERT_TRUE(truth) << truth.message();
  std::size_t same = 0;
  for (std::size_t i = 0; i < doc->size(); ++i) same += doc->labels().raw(i) == truth->raw(i);
  const double accuracy = double(same) / doc->size();
  EXPECT_GT(accuracy, 0.975);  // `lps propagate`: 98.06%
  EXPECT_TRUE(window->studioStatusBar()->currentMessage().contains("(poses)"));

  auto dataset = SemanticKittiDataset::open(run);
  ASSERT_TRUE(dataset) << dataset.message();
  const SequenceInfo& info = dataset->sequences().front();
  auto source = SemanticKittiDataset::loadScan(info.scans[0]);
  auto labels = SemanticKittiDataset::loadLabels(info.scans[0], source->size());
  auto poses = dataset->lidarPoses(info.name);
  ASSERT_TRUE(source && labels && poses);
  auto m = sourceToTargetFromPoses(*poses, 0, 1);
  ASSERT_TRUE(m) << m.message();
  EXPECT_EQ(doc->labels(), carryLabels(*source, *labels, doc->scan(), *m).labels);
}

}  // namespace
}  // namespace lps

// The Assist tools in the lps-studio window (run under xvfb-run): the G and Shift+G keys label
// exactly the points segmentGround finds, as one undo step, with the prediction's road /
// sidewalk / terrain / parking where it has them; the cluster tool (C) previews and picks
// exactly the cluster clusterObjects finds.

#include <gtest/gtest.h>

#include <QApplication>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <filesystem>

#include "model/assist/GroundSegmentation.h"
#include "model/assist/ObjectClusters.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "tests/assist/AssistWindow.h"
#include "widgets/assist/ClusterPicking.h"
#include "widgets/assist/GroundLabelling.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/selection/ViewSelectionModel.h"

namespace lps {
namespace {

using test::kAssistLabels0;
using test::kAssistScan0;
using test::openUnlabelledScan;

// Each test: the window showing a dataset that holds scan 0 without labels, so that every point
// starts unlabelled, with the scan's document open.
class UnlabelledScanWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    LPS_REQUIRE_DISPLAY();
    LPS_REQUIRE_SHARED_DATA();
    window_ = openUnlabelledScan(dir_);
    doc_ = window_->editing()->document();
    ASSERT_NE(doc_, nullptr);
  }

  test::TempDir dir_;
  std::unique_ptr<MainWindow> window_;
  AnnotationDocument* doc_ = nullptr;
};

using GroundLabellingWindow = UnlabelledScanWindow;
using ClusterPickingWindow = UnlabelledScanWindow;

std::vector<uint8_t> groundOfScan0() {
  auto scan = readPointCloud(test::sharedData(kAssistScan0));
  EXPECT_TRUE(scan) << scan.message();
  return scan ? segmentGround(*scan).is_ground : std::vector<uint8_t>();
}

TEST_F(GroundLabellingWindow, GLabelsTheGroundWithThePaletteClassInOneUndoStep) {
  MainWindow* window = window_.get();
  AnnotationDocument* doc = doc_;
  const std::vector<uint8_t> ground = groundOfScan0();
  ASSERT_EQ(ground.size(), doc->size());
  window->editing()->setCurrentClass(72);  // terrain
  QTest::keyClick(window, Qt::Key_G);
  ASSERT_TRUE(QTest::qWaitFor([&] { return doc->canUndo(); }, 10000));
  std::size_t labelled = 0;
  for (std::size_t i = 0; i < doc->size(); ++i) {
    ASSERT_EQ(doc->labels().raw(i), ground[i] ? 72u : 0u) << "point " << i;
    labelled += ground[i];
  }
  EXPECT_GT(labelled, doc->size() / 3);
  EXPECT_EQ(doc->undoName(), "Label ground");
  ASSERT_TRUE(doc->undo());
  EXPECT_FALSE(doc->canUndo());  // one step
  for (std::size_t i = 0; i < doc->size(); ++i) ASSERT_EQ(doc->labels().raw(i), 0u);
}

TEST_F(GroundLabellingWindow, ShiftGSplitsByThePredictionAndAThingClassIsRefused) {
  MainWindow* window = window_.get();
  AnnotationDocument* doc = doc_;
  GroundLabelling* tool = GroundLabelling::of(window);
  ASSERT_NE(tool, nullptr);

  window->editing()->setCurrentClass(10);  // car: not a ground class
  EXPECT_FALSE(tool->labelGround());
  window->editing()->setCurrentClass(49);         // other-ground
  EXPECT_FALSE(tool->labelGroundByPrediction());  // no prediction yet
  EXPECT_FALSE(doc->canUndo());

  // The ground truth stands in for a network's prediction.
  auto truth = readLabelFile(test::sharedData(kAssistLabels0), doc->size());
  ASSERT_TRUE(truth) << truth.message();
  ASSERT_TRUE(window->attachPrediction(0, *truth, {}));
  doc = window->editing()->document();
  QTest::keyClick(window, Qt::Key_G, Qt::ShiftModifier);
  ASSERT_TRUE(QTest::qWaitFor([&] { return doc->canUndo(); }, 10000));
  const std::vector<uint8_t> ground = groundOfScan0();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < doc->size(); ++i) {
    const uint32_t predicted = truth->semantic(i);
    const uint32_t expected =
        !ground[i]                                                                   ? 0u
        : (predicted == 40 || predicted == 44 || predicted == 48 || predicted == 72) ? predicted
                                                                                     : 49u;
    ASSERT_EQ(doc->labels().raw(i), expected) << "point " << i;
    kept += ground[i] && expected != 49u;
  }
  EXPECT_GT(kept, doc->size() / 4);
  EXPECT_EQ(doc->undoName(), "Label ground (prediction)");
}

TEST_F(ClusterPickingWindow, HoverPreviewsTheClusterAndAClickMakesItAnInstance) {
  MainWindow* window = window_.get();
  AnnotationDocument* doc = doc_;
  ClusterPicking* tool = ClusterPicking::of(window);
  ASSERT_NE(tool, nullptr);

  // Independently: the clusters of the scan, and a pixel whose closest point is a large car.
  auto scan = readPointCloud(test::sharedData(kAssistScan0));
  ASSERT_TRUE(scan) << scan.message();
  auto truth = readLabelFile(test::sharedData(kAssistLabels0), scan->size());
  ASSERT_TRUE(truth) << truth.message();
  const ObjectClusters clusters = clusterObjects(*scan, segmentGround(*scan).is_ground);
  const RangeImage& image = window->currentScan()->image;
  int pixel = -1;
  for (int p = 0; p < image.pixelCount() && pixel < 0; ++p) {
    const int32_t point = image.closestPoint(p);
    if (point >= 0 && truth->semantic(point) == 10 && clusters.cluster_of_point[point] != 0 &&
        clusters.sizes[clusters.cluster_of_point[point] - 1] > 200) {
      pixel = p;
    }
  }
  ASSERT_GE(pixel, 0);
  const uint32_t id = clusters.cluster_of_point[image.closestPoint(pixel)];
  std::vector<uint32_t> expected;
  for (std::size_t i = 0; i < scan->size(); ++i) {
    if (clusters.cluster_of_point[i] == id) expected.push_back(static_cast<uint32_t>(i));
  }

  QTest::keyClick(window, Qt::Key_C);
  ASSERT_TRUE(QTest::qWaitFor([&] { return tool->isActive(); }, 5000));
  window->selection()->hoverPixel(pixel);
  EXPECT_EQ(tool->preview(), expected);

  window->editing()->setCurrentClass(10);
  emit window->rangeView()->pixelClicked(pixel);
  ASSERT_TRUE(doc->canUndo());
  const uint32_t made = doc->labels().instance(expected.front());
  EXPECT_GT(made, 0u);
  for (std::size_t i = 0; i < doc->size(); ++i) {
    const bool in = std::binary_search(expected.begin(), expected.end(), static_cast<uint32_t>(i));
    ASSERT_EQ(doc->labels().raw(i), in ? PanopticLabels::compose(10, made) : 0u) << i;
  }
  ASSERT_TRUE(doc->undo());
  EXPECT_FALSE(doc->canUndo());  // one step
}

}  // namespace
}  // namespace lps

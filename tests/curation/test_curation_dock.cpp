// The curation dock: sliders preview exactly the expected labels in the views, buttons take
// instance and scan decisions, and the export writes the expected labels and manifest.

#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "model/colouring/PointColouring.h"
#include "model/io/AtomicFile.h"
#include "tests/curation/ExpectedCuration.h"
#include "tests/support/RunCommand.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/curation/CurationDock.h"
#include "widgets/rangeview/RangeImageView.h"

namespace lps {
namespace {

void click(CurationDock* dock, const char* name) {
  auto* button = dock->findChild<QPushButton*>(name);
  ASSERT_NE(button, nullptr) << name;
  QTest::mouseClick(button, Qt::LeftButton);
}

TEST(CurationDock, SlidersPreviewButtonsDecideAndExportWritesTheCuratedSet) {
  LPS_REQUIRE_DISPLAY();
  test::TempDir dir;
  const std::string root = dir.file("pseudo");
  test::writeHandMadeSet(root);
  LpsStudioWindow window(test::studioSchema(),
                         StudioOptions().useSettings(false).errorDialogs(false));
  window.resize(1400, 900);
  window.show();
  auto* dock = window.findChild<CurationDock*>("CurationDock");
  ASSERT_NE(dock, nullptr);
  QSignalSpy shown(&window, &MainWindow::scanShown);
  ASSERT_TRUE(dock->openSet(QString::fromStdString(root)));
  ASSERT_TRUE(test::waitForScan(window, shown, 0));
  ASSERT_EQ(dock->currentScan(), 0);
  EXPECT_EQ(dock->pLimitSlider()->value(), 50);  // the generator's P_limit

  // Sliders: softmax 0.35, P_limit 20, score 0.
  dock->softmaxSlider()->setValue(35);
  dock->pLimitSlider()->setValue(20);
  const CurationThresholds t = CurationThresholds().pLimit(20).softmaxThreshold(0.35);
  ASSERT_NE(dock->currentPreview(), nullptr);
  EXPECT_EQ(dock->currentPreview()->labels, test::expectedCuratedLabels(0, t));
  // The views show the preview: each pixel in the semantic colour of its closest point.
  const std::vector<Rgb> colours = semanticColours(dock->currentPreview()->labels, window.schema());
  const RangeImage& image = window.currentScan()->image;
  int checked = 0;
  for (int pixel = 0; pixel < image.pixelCount(); ++pixel) {
    const int32_t point = image.closestPoint(pixel);
    if (point < 0) continue;
    const QColor c =
        window.rangeView()->image().pixelColor(pixel % image.width(), pixel / image.width());
    ASSERT_EQ(c.red(), colours[static_cast<std::size_t>(point)].r) << pixel;
    ASSERT_EQ(c.blue(), colours[static_cast<std::size_t>(point)].b) << pixel;
    ++checked;
  }
  EXPECT_GT(checked, 0);

  // Raise P_limit so the person (30 points) goes, then accept it with the button; reject car 3.
  dock->pLimitSlider()->setValue(40);
  QTableWidget* table = dock->candidateTable();
  ASSERT_EQ(table->rowCount(), 3);
  EXPECT_EQ(table->item(1, 6)->text(), "below_p_limit");
  table->selectRow(1);
  click(dock, "CurationAcceptInstance");
  table->selectRow(2);
  click(dock, "CurationRejectInstance");
  EXPECT_EQ(table->item(1, 6)->text(), "accepted");
  EXPECT_EQ(table->item(2, 6)->text(), "rejected");
  const CurationThresholds t40 = CurationThresholds().pLimit(40).softmaxThreshold(0.35);
  const std::map<uint32_t, InstanceDecision> decisions = {{2, InstanceDecision::kAccept},
                                                          {3, InstanceDecision::kReject}};
  EXPECT_EQ(dock->currentPreview()->labels, test::expectedCuratedLabels(0, t40, decisions));
  click(dock, "CurationAcceptScan");

  // Scan 1: the window's labels (the set's written labels, nothing edited) become hand edits.
  dock->scanList()->setCurrentRow(1);
  ASSERT_TRUE(test::waitForScan(window, shown, 1));
  click(dock, "CurationTakeEdit");
  auto written1 = readLabelFile(root + "/sequences/08/labels/000001.label");
  ASSERT_TRUE(written1);
  ASSERT_NE(dock->session()->editedLabels(1), nullptr);
  EXPECT_EQ(*dock->session()->editedLabels(1), *written1);

  // Scan 2 rejected as a whole.
  dock->scanList()->setCurrentRow(2);
  ASSERT_TRUE(test::waitForScan(window, shown, 2));
  EXPECT_EQ(dock->currentScan(), 2);
  click(dock, "CurationRejectScan");

  QSignalSpy exported(dock, &CurationDock::exportFinished);
  const std::string out = dir.file("curated");
  dock->exportTo(QString::fromStdString(out));
  ASSERT_TRUE(exported.wait(30000));
  ASSERT_TRUE(exported.first().at(0).toBool()) << exported.first().at(1).toString().toStdString();
  auto labels0 = readLabelFile(out + "/sequences/08/labels/000000.label");
  ASSERT_TRUE(labels0) << labels0.message();
  EXPECT_EQ(*labels0, test::expectedCuratedLabels(0, t40, decisions));
  auto labels1 = readLabelFile(out + "/sequences/08/labels/000001.label");
  ASSERT_TRUE(labels1);
  EXPECT_EQ(*labels1, *written1);
  EXPECT_NE(*labels1, test::expectedCuratedLabels(1, t40));
  EXPECT_FALSE(std::filesystem::exists(out + "/sequences/08/labels/000002.label"));
  const nlohmann::json m = nlohmann::json::parse(*readWholeFile(out + "/manifest.json"));
  EXPECT_EQ(m["thresholds"]["p_limit"], 40);
  EXPECT_EQ(m["thresholds"]["softmax_threshold"], 0.35);
  EXPECT_EQ(m["scans"]["rejected"], nlohmann::json::array({"08/000002"}));
  EXPECT_EQ(m["scans"]["accepted"], nlohmann::json::array({"08/000000"}));
  EXPECT_EQ(m["scans"]["edited_by_hand"], nlohmann::json::array({"08/000001"}));
  EXPECT_EQ(m["classes"]["person"]["accepted_by_hand"], 1);
  EXPECT_EQ(m["classes"]["car"]["rejected_by_hand"], 1);
}

// A set in the generator's layout made from a simulated scan's ground truth: every GT thing
// instance is a candidate. With every threshold at 0 the preview is the ground truth itself.
TEST(CurationDock, ASetMadeFromSimulatedGroundTruthPreviewsItUnchangedAtZeroThresholds) {
  LPS_REQUIRE_DISPLAY();
  namespace fs = std::filesystem;
  test::TempDir dir;
  const test::CommandResult r = test::runCommand(test::lpsBinary() + " simulate --out " +
                                                 dir.file("sim") + " --sequences 08 --scans 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const LabelSchema schema = test::studioSchema();
  const fs::path seq = fs::path(dir.file("pseudo")) / "sequences" / "08";
  for (const char* sub : {"velodyne", "labels", "network_labels", "confidence"}) {
    fs::create_directories(seq / sub);
  }
  fs::create_symlink(dir.file("sim") + "/sequences/08/velodyne/000000.bin",
                     seq / "velodyne" / "000000.bin");
  auto gt = readLabelFile(dir.file("sim") + "/sequences/08/labels/000000.label");
  ASSERT_TRUE(gt) << gt.message();
  ASSERT_TRUE(writeLabelFile((seq / "labels" / "000000.label").string(), *gt));
  ASSERT_TRUE(writeLabelFile((seq / "network_labels" / "000000.label").string(), *gt));
  std::vector<float> confidence(gt->size());
  for (std::size_t i = 0; i < confidence.size(); ++i) {
    confidence[i] = static_cast<float>((i * 7919) % 1000) / 1000.f;
  }
  ASSERT_TRUE(writePointConfidenceFile((seq / "confidence" / "000000.conf").string(), confidence));
  std::map<uint32_t, std::pair<uint32_t, int64_t>> things;  // instance -> class, points
  for (std::size_t i = 0; i < gt->size(); ++i) {
    const int learning = schema.toLearning(gt->semantic(i));
    if (gt->instance(i) == 0 || learning < 0 || !schema.isThing(learning)) continue;
    things[gt->instance(i)].first = gt->semantic(i);
    ++things[gt->instance(i)].second;
  }
  ASSERT_FALSE(things.empty());
  std::ofstream table(seq / "candidates.csv");
  table << "scan,instance_id,class,raw_class,learning_class,score,points,mean_confidence,status\n";
  for (const auto& [id, c] : things) {
    table << "000000," << id << "," << schema.rawName(c.first) << "," << c.first << ","
          << schema.toLearning(c.first) << "," << 0.3 + 0.7 * ((id * 37) % 100) / 100.0 << ","
          << c.second << ",0.5,kept\n";
  }
  table.close();
  std::ofstream(dir.file("pseudo") + "/manifest.json") << R"({"p_limit": 50})";

  LpsStudioWindow window(test::studioSchema(),
                         StudioOptions().useSettings(false).errorDialogs(false));
  window.resize(1600, 1000);
  window.show();
  auto* dock = window.findChild<CurationDock*>("CurationDock");
  ASSERT_NE(dock, nullptr);
  QSignalSpy shown(&window, &MainWindow::scanShown);
  ASSERT_TRUE(dock->openSet(QString::fromStdString(dir.file("pseudo"))));
  ASSERT_TRUE(test::waitForScan(window, shown, 0));
  EXPECT_EQ(dock->candidateTable()->rowCount(), static_cast<int>(things.size()));
  dock->setThresholds(CurationThresholds().pLimit(0));
  ASSERT_NE(dock->currentPreview(), nullptr);
  EXPECT_EQ(dock->currentPreview()->labels, *gt);
  // Thresholds as an annotator might set them, for the README picture.
  dock->setThresholds(CurationThresholds().pLimit(100).softmaxThreshold(0.2).minScore(0.4));
  EXPECT_LT(dock->currentPreview()->points_labelled, static_cast<int64_t>(gt->size()));
  if (const char* shots = std::getenv("LPS_README_SCREENSHOTS")) {
    window.screenshot().save(QString(shots) + "/curation-preview.png");
  }
}

TEST(CurationDock, ReportsASetThatCannotOpen) {
  LPS_REQUIRE_DISPLAY();
  test::TempDir dir;
  LpsStudioWindow window(test::studioSchema(),
                         StudioOptions().useSettings(false).errorDialogs(false));
  auto* dock = window.findChild<CurationDock*>("CurationDock");
  ASSERT_NE(dock, nullptr);
  EXPECT_FALSE(dock->openSet(QString::fromStdString(dir.file("none"))));
  EXPECT_EQ(dock->session(), nullptr);
}

}  // namespace
}  // namespace lps

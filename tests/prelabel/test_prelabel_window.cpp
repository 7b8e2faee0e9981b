// Pre-labelling in the lps-studio window (run under xvfb-run): a simulated sequence (`lps
// simulate`) predicted with a small random-weight model file. The expected values come from
// running the Predictor facade directly and from the labels before each acceptance, point by
// point, not from the acceptance code.

#include <gtest/gtest.h>

#include <QApplication>
#include <QSignalSpy>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <algorithm>
#include <cstdlib>
#include <future>
#include <map>
#include <memory>
#include <set>

#include "inference/Predictor.h"
#include "inference/WeightsFile.h"
#include "model/annotation/MovingClasses.h"
#include "model/io/SemanticKittiDataset.h"
#include "tests/support/RunCommand.h"
#include "tests/support/TestData.h"
#include "tests/support/TinyArchitecture.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/editing/InstancePanelDock.h"
#include "widgets/navigator/ScanNavigatorDock.h"
#include "widgets/prelabel/PredictionProgress.h"
#include "widgets/prelabel/PredictionRun.h"
#include "widgets/prelabel/Prelabelling.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/window/ErrorReporter.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {
namespace {

constexpr int kScans = 5;

class PrelabelWindow : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>();
    const test::CommandResult sim =
        test::runCommand(test::lpsBinary() + " simulate --out " + dir_->file("data") +
                         " --sequences 00 --scans " + std::to_string(kScans) + " --seed 11");
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    const Status made = inference::createRandomWeightsFile(test::tinyArchitecture(),
                                                           test::studioSchema(), 5, modelPath());
    ASSERT_TRUE(made) << made.message();
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::string modelPath() { return dir_->file("tiny.h5"); }
  static std::string datasetPath() { return dir_->file("data"); }

  void SetUp() override {
    LPS_REQUIRE_DISPLAY();
    window_ = std::make_unique<LpsStudioWindow>(
        test::studioSchema(),
        StudioOptions().useSettings(false).errorDialogs(false).unsavedAnswer("discard"));
    window_->resize(1400, 900);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    QSignalSpy shown(window_.get(), &MainWindow::scanShown);
    ASSERT_TRUE(window_->openPath(QString::fromStdString(datasetPath())));
    ASSERT_TRUE(test::waitForScan(*window_, shown, 0));
    prelabel_ = Prelabelling::of(window_.get());
    ASSERT_NE(prelabel_, nullptr);
    prelabel_->setModelPath(QString::fromStdString(modelPath()));
  }

  // Predicts the scan on screen and waits for the run to end.
  void predictCurrent() {
    QSignalSpy finished(prelabel_, &Prelabelling::predictionFinished);
    ASSERT_TRUE(prelabel_->predictCurrentScan());
    ASSERT_TRUE(finished.wait(60000));
    ASSERT_EQ(finished.front().at(1).toString(), QString());
  }

  // What the facade predicts for scan `index`, with the options the window's run uses.
  inference::Prediction directPrediction(int index) {
    auto predictor = inference::Predictor::load(modelPath(), window_->schema(),
                                                prelabel_->run()->predictorOptions());
    EXPECT_TRUE(predictor) << (predictor ? "" : predictor.message());
    auto scan = SemanticKittiDataset::loadScan(window_->catalogue()->entry(index));
    EXPECT_TRUE(scan);
    auto prediction = predictor->predict(*scan);
    EXPECT_TRUE(prediction) << (prediction ? "" : prediction.message());
    return std::move(prediction.value());
  }

  AnnotationDocument& document() { return *window_->editing()->document(); }

  static std::unique_ptr<test::TempDir> dir_;
  std::unique_ptr<MainWindow> window_;
  Prelabelling* prelabel_ = nullptr;
};

std::unique_ptr<test::TempDir> PrelabelWindow::dir_;

// Checks that exactly `changed` points took the prediction and every other point kept its label
// from `before`. A predicted instance id may be renamed when a kept point uses it; the renaming
// must then be one-to-one per predicted instance and use an id no kept point has.
void expectAccepted(const std::vector<uint32_t>& before, const PanopticLabels& after,
                    const PanopticLabels& predicted, const std::vector<uint8_t>& changed) {
  ASSERT_EQ(after.size(), before.size());
  std::set<std::pair<uint32_t, uint32_t>> kept_ids;
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (!changed[i] && (before[i] >> 16) != 0) {
      kept_ids.insert({instanceSpaceOf(before[i] & 0xFFFFu), before[i] >> 16});
    }
  }
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> renamed;
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (!changed[i]) {
      mismatches += after.raw(i) != before[i];
      continue;
    }
    mismatches += after.semantic(i) != predicted.semantic(i);
    if (predicted.instance(i) == 0) {
      mismatches += after.instance(i) != 0;
      continue;
    }
    const std::pair<uint32_t, uint32_t> key{instanceSpaceOf(predicted.semantic(i)),
                                            predicted.instance(i)};
    auto [it, fresh] = renamed.insert({key, after.instance(i)});
    mismatches += it->second != after.instance(i);
    if (after.instance(i) != predicted.instance(i)) {
      mismatches += kept_ids.count({key.first, after.instance(i)}) != 0;
    }
  }
  EXPECT_EQ(mismatches, 0u);
}

TEST_F(PrelabelWindow, PredictingTheScanFillsTheLayerAsThePredictorDoes) {
  predictCurrent();
  ScanPredictionPtr layer = prelabel_->layer().find(0);
  ASSERT_NE(layer, nullptr);
  const std::size_t n = window_->currentScan()->pointCount();
  ASSERT_EQ(layer->size(), n);
  const inference::Prediction direct = directPrediction(0);
  EXPECT_EQ(layer->labels.values(), direct.labels.values());
  EXPECT_EQ(layer->confidence, direct.confidence);
  // The scan on screen carries it: confidence mode (Alt+5) shows the layer's confidence.
  ASSERT_TRUE(window_->currentScan()->hasPrediction());
  EXPECT_EQ(window_->currentScan()->confidence, direct.confidence);
  EXPECT_TRUE(window_->isColourModeEnabled(ColourMode::kConfidence));
  EXPECT_TRUE(window_->isColourModeEnabled(ColourMode::kError));
  // Predicting does not touch the labels being edited.
  EXPECT_FALSE(document().isDirty());
}

// Issue 19, items 9 and 10: what a real prediction run changes outside the layer. The tool bar's
// colour modes drop "(needs ...)", every predicted scan of the sequence is marked predicted in
// the navigator beside its other marks (before: only the scan on screen, and "predicted"
// replaced "labelled"), and in confidence mode the status bar names the hovered point's
// predicted class and confidence.
TEST_F(PrelabelWindow, APredictionRunUpdatesToolBarNavigatorAndStatusBar) {
  auto* bar = window_->findChild<QToolBar*>("MainToolBar");
  ASSERT_NE(bar, nullptr);
  auto button = [&](ColourMode mode) {
    for (QAction* a : bar->actions()) {
      if (a->data().toString() != QString::fromStdString(colourModeName(mode))) continue;
      auto* b = qobject_cast<QToolButton*>(bar->widgetForAction(a));
      if (b) return b->text();
    }
    return QString("no button");
  };
  EXPECT_EQ(button(ColourMode::kConfidence), "Confidence (needs a model)");
  EXPECT_EQ(button(ColourMode::kError), "Error (needs labels and a prediction)");
  ScanNavigatorDock* navigator = window_->navigator();
  const QString labelled = window_->catalogue()->entry(0).has_labels ? "labelled" : "unlabelled";
  EXPECT_EQ(navigator->statusText(3).toStdString(), labelled.toStdString());

  QSignalSpy finished(prelabel_, &Prelabelling::predictionFinished);
  ASSERT_TRUE(prelabel_->predictSequence());
  ASSERT_TRUE(finished.wait(120000));
  ASSERT_EQ(prelabel_->layer().size(), static_cast<std::size_t>(kScans));
  EXPECT_EQ(button(ColourMode::kConfidence), "Confidence");
  EXPECT_EQ(button(ColourMode::kError), "Error");
  for (int k = 0; k < kScans; ++k) {
    EXPECT_EQ(navigator->statusText(k).toStdString(), (labelled + ", predicted").toStdString())
        << "scan " << k;
  }

  // Hover the closest point of an occupied pixel in confidence mode.
  const RangeImage& image = window_->currentScan()->image;
  int pixel = image.pixelIndex(image.height() / 2, image.width() / 2);
  while (image.pointCountAt(pixel) == 0) ++pixel;
  const auto point = static_cast<std::size_t>(image.closestPoint(pixel));
  ScanPredictionPtr layer = prelabel_->layer().find(0);
  ASSERT_NE(layer, nullptr);
  window_->setColourMode(ColourMode::kConfidence);
  RangeImageView* view = window_->rangeView();
  QMouseEvent move(QEvent::MouseMove, view->pixelCentre(pixel), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QApplication::sendEvent(view, &move);
  const uint32_t predicted = layer->labels.semantic(point);
  const QString expected = QString("predicted %1 (%2), confidence %3")
                               .arg(QString::fromStdString(window_->schema().rawName(predicted)))
                               .arg(predicted)
                               .arg(double(layer->confidence[point]), 0, 'f', 3);
  const QString text = window_->studioStatusBar()->cursorText();
  EXPECT_TRUE(text.contains(QString("point %1,").arg(point)) && text.contains(expected))
      << text.toStdString() << " lacks " << expected.toStdString();
}

TEST_F(PrelabelWindow, AcceptingForUnlabelledPointsChangesExactlyThoseAndUndoes) {
  predictCurrent();
  ScanPredictionPtr layer = prelabel_->layer().find(0);
  ASSERT_NE(layer, nullptr);
  // Every third point unlabelled, as if the annotator had only done part of the scan.
  std::vector<uint32_t> cleared;
  for (uint32_t i = 0; i < document().size(); i += 3) cleared.push_back(i);
  ASSERT_TRUE(document().assignClass(cleared, 0));
  const std::vector<uint32_t> before = document().labels().values();
  std::vector<uint8_t> changed(before.size(), 0);
  for (std::size_t i = 0; i < before.size(); ++i) changed[i] = (before[i] & 0xFFFFu) == 0;
  const std::size_t steps = document().history().size();

  ASSERT_TRUE(prelabel_->acceptUnlabelled());
  expectAccepted(before, document().labels(), layer->labels, changed);
  EXPECT_EQ(document().history().size(), steps + 1);
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (changed[i] && layer->labels.semantic(i) != 0) {
      ASSERT_EQ(document().provenance()[i], Provenance::kPredicted) << i;
    }
  }
  ASSERT_TRUE(window_->undoAction()->isEnabled());
  window_->undoAction()->trigger();
  EXPECT_EQ(document().labels().values(), before);  // byte for byte
}

TEST_F(PrelabelWindow, AcceptAllAndPerInstanceAreOneStepEach) {
  predictCurrent();
  ScanPredictionPtr layer = prelabel_->layer().find(0);
  ASSERT_NE(layer, nullptr);
  const std::vector<uint32_t> original = document().labels().values();
  const std::size_t steps = document().history().size();

  ASSERT_TRUE(prelabel_->acceptAll());
  EXPECT_EQ(document().labels().values(), layer->labels.values());
  EXPECT_EQ(document().history().size(), steps + 1);
  window_->undoAction()->trigger();
  EXPECT_EQ(document().labels().values(), original);

  // Per instance: the instance panel's selection; its points take the prediction, no others.
  const std::vector<InstanceSummary> instances = listInstances(document().labels());
  ASSERT_FALSE(instances.empty()) << "the simulated scan has thing instances";
  const InstanceRef target = instances.front().ref;
  window_->session()->instancePanel()->selectInstances({target});
  ASSERT_EQ(window_->session()->instancePanel()->selectedInstances(),
            std::vector<InstanceRef>{target});
  std::vector<uint8_t> changed(original.size(), 0);
  for (uint32_t p : instanceMembers(document().labels(), target)) changed[p] = 1;
  bool differs = false;  // a random model does not predict this instance exactly
  for (std::size_t i = 0; i < original.size(); ++i) {
    differs |= changed[i] && layer->labels.raw(i) != original[i];
  }
  ASSERT_TRUE(differs);
  ASSERT_TRUE(prelabel_->acceptSelectedInstances());
  EXPECT_EQ(document().undoName(), "Accept prediction (instances)");
  EXPECT_FALSE(document().canRedo());
  expectAccepted(original, document().labels(), layer->labels, changed);
  window_->undoAction()->trigger();
  EXPECT_EQ(document().labels().values(), original);
}

TEST_F(PrelabelWindow, LowConfidenceFilterLeavesOnlyUncertainPointsEditable) {
  predictCurrent();
  ScanPredictionPtr layer = prelabel_->layer().find(0);
  ASSERT_NE(layer, nullptr);
  // A threshold halfway between the lowest and highest confidence splits the scan.
  const auto [lo, hi] = std::minmax_element(layer->confidence.begin(), layer->confidence.end());
  ASSERT_LT(*lo, *hi);
  const float threshold = 0.5f * (*lo + *hi);
  prelabel_->setThreshold(threshold);
  prelabel_->setLowConfidenceOnly(true);
  const std::vector<uint8_t>& editable = window_->editing()->editable();
  ASSERT_EQ(editable.size(), layer->size());
  std::size_t wrong = 0, low = 0;
  for (std::size_t i = 0; i < editable.size(); ++i) {
    const bool expected = layer->confidence[i] < threshold;
    low += expected;
    wrong += (editable[i] != 0) != expected;
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(low, 0u);
  EXPECT_LT(low, editable.size());
  // LPS_README_SCREENSHOTS=DIR keeps a picture of this state for the README.
  if (const char* shots = std::getenv("LPS_README_SCREENSHOTS")) {
    window_->setColourMode(ColourMode::kConfidence);  // recolours at once; screenshot() renders
    window_->screenshot().save(QString(shots) + "/prelabel-low-confidence.png");
  }
  // Accepting all now touches only the low-confidence points.
  const std::vector<uint32_t> before = document().labels().values();
  std::vector<uint8_t> changed(editable.begin(), editable.end());
  prelabel_->acceptAll();
  expectAccepted(before, document().labels(), layer->labels, changed);
  prelabel_->setLowConfidenceOnly(false);
  for (uint8_t e : window_->editing()->editable()) ASSERT_EQ(e, 1);
}

TEST_F(PrelabelWindow, CancelStopsASequencePredictionBeforeTheNextScan) {
  // The worker holds after its second scan until the test has pressed Cancel, so the cancel
  // lands at a known point of the run whatever the machine's speed: exactly two scans are
  // predicted.
  auto gate = std::make_shared<std::promise<void>>();
  prelabel_->run()->setScanDoneHook([opened = gate->get_future().share()](int done) {
    if (done == 2) opened.wait();
  });
  struct OpenAtExit {  // an early failed assertion must not leave the worker waiting
    std::shared_ptr<std::promise<void>> gate;
    ~OpenAtExit() {
      try {
        gate->set_value();
      } catch (const std::future_error&) {  // already opened
      }
    }
  } open_at_exit{gate};
  QSignalSpy predicted(prelabel_, &Prelabelling::scanPredicted);
  QSignalSpy finished(prelabel_, &Prelabelling::predictionFinished);
  ASSERT_TRUE(prelabel_->predictSequence());
  EXPECT_TRUE(prelabel_->progress()->isVisible());
  // The UI thread receives the results while the worker is still on the run.
  ASSERT_TRUE(QTest::qWaitFor([&] { return predicted.count() == 2; }, 120000));
  EXPECT_TRUE(prelabel_->isRunning());
  EXPECT_EQ(finished.count(), 0);
  prelabel_->progress()->cancelButton()->click();
  gate->set_value();
  ASSERT_TRUE(finished.count() > 0 || finished.wait(60000));
  EXPECT_TRUE(finished.front().at(0).toBool());  // cancelled
  EXPECT_EQ(finished.front().at(1).toString(), QString());
  EXPECT_EQ(prelabel_->layer().size(), 2u);
  EXPECT_EQ(predicted.count(), 2);
  EXPECT_FALSE(prelabel_->progress()->isVisible());
  prelabel_->run()->waitForFinished();
  prelabel_->run()->setScanDoneHook(nullptr);

  // Next uncertain scan (Ctrl+U) goes to the most uncertain predicted scan other than this one.
  const std::vector<std::size_t> order = prelabel_->layer().byUncertainty(prelabel_->threshold());
  ASSERT_FALSE(order.empty());
  QSignalSpy shown(window_.get(), &MainWindow::scanShown);
  ASSERT_TRUE(prelabel_->showNextUncertain());
  const auto expected = prelabel_->layer().nextUncertain(std::size_t{0}, prelabel_->threshold());
  ASSERT_TRUE(expected);
  EXPECT_EQ(*expected, 1u);  // the other predicted scan
  ASSERT_TRUE(test::waitForScan(*window_, shown, static_cast<int>(*expected)));
  EXPECT_TRUE(window_->currentScan()->hasPrediction());  // the layer follows the scan
}

TEST_F(PrelabelWindow, TwoThreadsPredictTwoScansAtOnceWithTheResultsOfOne) {
  // Two predictor threads on a sequence: two scans in flight, one operator thread each. The
  // results arrive in scan order and are, bit for bit, what one thread predicts.
  prelabel_->run()->setPredictorOptions(
      inference::PredictorOptions(prelabel_->run()->predictorOptions()).setThreads(2));
  QSignalSpy predicted(prelabel_->run(), &PredictionRun::scanPredicted);
  QSignalSpy finished(prelabel_, &Prelabelling::predictionFinished);
  ASSERT_TRUE(prelabel_->predictSequence());
  ASSERT_TRUE(finished.wait(120000));
  ASSERT_EQ(finished.front().at(1).toString(), QString());
  ASSERT_EQ(predicted.count(), kScans);
  for (int k = 0; k < kScans; ++k) EXPECT_EQ(predicted.at(k).at(0).toInt(), k);
  ASSERT_EQ(prelabel_->layer().size(), static_cast<std::size_t>(kScans));

  auto one_thread = inference::Predictor::load(
      modelPath(), window_->schema(),
      inference::PredictorOptions(prelabel_->run()->predictorOptions()).setThreads(1));
  ASSERT_TRUE(one_thread) << one_thread.message();
  for (int k = 0; k < kScans; ++k) {
    auto scan = SemanticKittiDataset::loadScan(window_->catalogue()->entry(k));
    ASSERT_TRUE(scan);
    auto expected = one_thread->predict(*scan);
    ASSERT_TRUE(expected) << expected.message();
    ScanPredictionPtr layer = prelabel_->layer().find(static_cast<std::size_t>(k));
    ASSERT_NE(layer, nullptr) << "scan " << k;
    EXPECT_EQ(layer->labels, expected->labels) << "scan " << k;
    EXPECT_EQ(layer->confidence, expected->confidence) << "scan " << k;
    EXPECT_EQ(layer->vote_share, expected->vote_share) << "scan " << k;
  }
}

TEST_F(PrelabelWindow, AMissingModelIsReportedAndNothingRuns) {
  QSignalSpy errors(window_->errors(), &ErrorReporter::errorOccurred);
  prelabel_->setModelPath(QString::fromStdString(dir_->file("absent.h5")));
  QSignalSpy finished(prelabel_, &Prelabelling::predictionFinished);
  ASSERT_TRUE(prelabel_->predictCurrentScan());
  ASSERT_TRUE(finished.wait(30000));
  EXPECT_FALSE(finished.front().at(1).toString().isEmpty());
  EXPECT_GE(errors.count(), 1);
  EXPECT_TRUE(prelabel_->layer().empty());
  EXPECT_FALSE(window_->currentScan()->hasPrediction());
}

}  // namespace
}  // namespace lps

#pragma once
// Pre-labelling in the window (Model menu): predict the current scan or its whole sequence with
// the bundled model or a chosen .h5 off the UI thread, keep the results as a layer of their own
// (PredictionLayer), show and compare them with the labels, filter to the low-confidence points,
// jump to the next uncertain scan, and accept the prediction into the annotation document for
// the unlabelled points, for all points or per instance, each acceptance one undo step.

#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "model/prelabel/PredictionLayer.h"

class QAction;
class QMenu;

namespace lps {

class StudioHost;
class PredictionProgress;
class PredictionRun;
class PrelabelDock;

// resources/models/efficientlps-lite.h5 where the resources are found (ResourcePaths.h).
QString bundledModelPath();

class Prelabelling : public QObject {
  Q_OBJECT
 public:
  // Adds the actions to `model_menu`, the dock and the status-bar progress (once per window).
  static Prelabelling* install(StudioHost* window, QMenu* model_menu);
  static Prelabelling* of(StudioHost* window);  // the installed one, or null

  // The model that predicts: the chosen file, else the bundled one; empty when neither exists.
  void setModelPath(const QString& path);
  QString modelPath() const;
  PredictionRun* run() const { return run_; }
  PrelabelDock* dock() const { return dock_; }
  PredictionProgress* progress() const { return progress_; }

  // False (and the reason reported) when no model is found, nothing is shown, or a run is on.
  bool predictCurrentScan();
  bool predictSequence();
  void cancel();
  bool isRunning() const;
  const PredictionLayer& layer() const { return layer_; }

  void setPredictionShown(bool on);
  bool predictionShown() const { return shown_; }
  void setLowConfidenceOnly(bool on);
  bool lowConfidenceOnly() const { return low_only_; }
  void setThreshold(float threshold);
  float threshold() const { return threshold_; }

  // Each is one undo step on the current scan's document; only points the filters leave
  // editable change. False when there is no prediction, no document or nothing to change.
  bool acceptUnlabelled();
  bool acceptAll();
  // The instances selected in the Instances panel, else the predicted instances under the
  // selected points.
  bool acceptSelectedInstances();
  bool acceptPoints(std::vector<uint32_t> points, const QString& name);

  // Shows the next predicted scan in order of uncertainty (PredictionLayer::nextUncertain).
  bool showNextUncertain();

 signals:
  void scanPredicted(int index);
  void predictionFinished(bool cancelled, QString error);

 private:
  Prelabelling(StudioHost* window, QMenu* model_menu);
  bool startRun(std::vector<int> indices, const QString& what);
  void onScanPredicted(int index, ScanPredictionPtr prediction);
  void onRunFinished(bool cancelled, const QString& error);
  void onScanShown(int index);
  // Attaches the layer's prediction to the scan on screen and applies the display choices.
  void applyToCurrentScan();
  void applyDisplay();
  void updateActions();
  void updateModelText();
  ScanPredictionPtr currentPrediction() const;

  StudioHost* window_;
  PredictionLayer layer_;
  PredictionRun* run_ = nullptr;
  PrelabelDock* dock_ = nullptr;
  PredictionProgress* progress_ = nullptr;
  QString chosen_model_;
  bool shown_ = false;
  bool low_only_ = false;
  float threshold_ = 0.5f;
  bool override_applied_ = false;  // the window shows our labels or mask now

  QAction* choose_model_ = nullptr;
  QAction* predict_scan_ = nullptr;
  QAction* predict_sequence_ = nullptr;
  QAction* cancel_ = nullptr;
  QAction* write_files_ = nullptr;
  QAction* show_prediction_ = nullptr;
  QAction* low_confidence_ = nullptr;
  QAction* accept_unlabelled_ = nullptr;
  QAction* accept_all_ = nullptr;
  QAction* accept_instances_ = nullptr;
  QAction* next_uncertain_ = nullptr;
};

}  // namespace lps

#pragma once
// The pre-labelling panel: which model predicts, what the layer of the current scan looks like
// (mean confidence, low-confidence points), showing it in place of the labels, the
// "low confidence only" filter with its threshold, and the accept buttons. It only reports
// requests; Prelabelling acts on them.

#include <QDockWidget>

class QCheckBox;
class QLabel;
class QPushButton;
class QSlider;

namespace lps {

class PrelabelDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit PrelabelDock(QWidget* parent = nullptr);

  void setModelText(const QString& text);
  void setLayerText(const QString& text);
  void setPredictionShown(bool on);
  void setLowConfidenceOnly(bool on);
  void setThreshold(float threshold);  // [0, 1]
  float threshold() const;
  void setAcceptEnabled(bool on);
  QString layerText() const;

 signals:
  void predictionShownToggled(bool on);
  void lowConfidenceOnlyToggled(bool on);
  void thresholdChanged(float threshold);
  void acceptUnlabelledRequested();
  void acceptAllRequested();
  void acceptInstancesRequested();

 private:
  QLabel* model_;
  QLabel* layer_;
  QCheckBox* shown_;
  QCheckBox* low_only_;
  QSlider* threshold_;
  QLabel* threshold_value_;
  QPushButton* accept_unlabelled_;
  QPushButton* accept_all_;
  QPushButton* accept_instances_;
};

}  // namespace lps

#include "widgets/prelabel/PrelabelDock.h"

#include <QCheckBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

namespace lps {

namespace {
constexpr int kSliderSteps = 100;  // threshold in hundredths
}

PrelabelDock::PrelabelDock(QWidget* parent) : QDockWidget(tr("Pre-labelling"), parent) {
  setObjectName("PrelabelDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  model_ = new QLabel(body);
  model_->setWordWrap(true);
  layer_ = new QLabel(tr("no prediction for this scan"), body);
  layer_->setWordWrap(true);
  shown_ = new QCheckBox(tr("Show the prediction instead of the labels"), body);
  low_only_ = new QCheckBox(tr("Low confidence only"), body);
  threshold_ = new QSlider(Qt::Horizontal, body);
  threshold_->setRange(0, kSliderSteps);
  threshold_->setObjectName("ConfidenceThreshold");
  threshold_value_ = new QLabel(body);
  accept_unlabelled_ = new QPushButton(tr("Accept for unlabelled points"), body);
  accept_all_ = new QPushButton(tr("Accept for all points"), body);
  accept_instances_ = new QPushButton(tr("Accept selected instances"), body);
  accept_instances_->setToolTip(
      tr("The instances selected in the Instances panel, or the predicted instances under the "
         "selected points"));
  for (QWidget* w : std::initializer_list<QWidget*>{model_, layer_, shown_, low_only_, threshold_,
                                                    threshold_value_, accept_unlabelled_,
                                                    accept_all_, accept_instances_}) {
    layout->addWidget(w);
  }
  layout->addStretch(1);
  setWidget(body);
  setThreshold(0.5f);
  setAcceptEnabled(false);

  connect(shown_, &QCheckBox::toggled, this, &PrelabelDock::predictionShownToggled);
  connect(low_only_, &QCheckBox::toggled, this, &PrelabelDock::lowConfidenceOnlyToggled);
  connect(threshold_, &QSlider::valueChanged, this, [this](int value) {
    threshold_value_->setText(tr("threshold %1").arg(value / double(kSliderSteps), 0, 'f', 2));
    emit thresholdChanged(static_cast<float>(value) / kSliderSteps);
  });
  connect(accept_unlabelled_, &QPushButton::clicked, this,
          &PrelabelDock::acceptUnlabelledRequested);
  connect(accept_all_, &QPushButton::clicked, this, &PrelabelDock::acceptAllRequested);
  connect(accept_instances_, &QPushButton::clicked, this, &PrelabelDock::acceptInstancesRequested);
}

void PrelabelDock::setModelText(const QString& text) { model_->setText(text); }

void PrelabelDock::setLayerText(const QString& text) { layer_->setText(text); }

QString PrelabelDock::layerText() const { return layer_->text(); }

void PrelabelDock::setPredictionShown(bool on) {
  QSignalBlocker block(shown_);
  shown_->setChecked(on);
}

void PrelabelDock::setLowConfidenceOnly(bool on) {
  QSignalBlocker block(low_only_);
  low_only_->setChecked(on);
}

void PrelabelDock::setThreshold(float threshold) {
  const int value = static_cast<int>(std::lround(threshold * kSliderSteps));
  {
    QSignalBlocker block(threshold_);
    threshold_->setValue(value);
  }
  threshold_value_->setText(tr("threshold %1").arg(value / double(kSliderSteps), 0, 'f', 2));
}

float PrelabelDock::threshold() const {
  return static_cast<float>(threshold_->value()) / kSliderSteps;
}

void PrelabelDock::setAcceptEnabled(bool on) {
  accept_unlabelled_->setEnabled(on);
  accept_all_->setEnabled(on);
  accept_instances_->setEnabled(on);
}

}  // namespace lps

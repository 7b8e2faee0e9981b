#include "widgets/prelabel/PredictionProgress.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>
#include <cmath>

namespace lps {

QString etaDescription(double seconds) {
  if (seconds < 0.0) return QString();
  const int whole = static_cast<int>(std::ceil(seconds));
  if (whole < 60) return QObject::tr("%1 s left").arg(whole);
  return QObject::tr("%1 min %2 s left").arg(whole / 60).arg(whole % 60, 2, 10, QChar('0'));
}

PredictionProgress::PredictionProgress(QWidget* parent) : QWidget(parent) {
  setObjectName("PredictionProgress");
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  what_ = new QLabel(this);
  bar_ = new QProgressBar(this);
  bar_->setMaximumWidth(180);
  bar_->setFormat(tr("%v / %m"));
  eta_ = new QLabel(this);
  cancel_ = new QToolButton(this);
  cancel_->setText(tr("Cancel"));
  cancel_->setObjectName("CancelPrediction");
  layout->addWidget(what_);
  layout->addWidget(bar_);
  layout->addWidget(eta_);
  layout->addWidget(cancel_);
  connect(cancel_, &QToolButton::clicked, this, &PredictionProgress::cancelRequested);
  hide();
}

void PredictionProgress::begin(const QString& what, int total) {
  what_->setText(what);
  bar_->setRange(0, total);
  bar_->setValue(0);
  eta_->setText(tr("loading the model"));
  cancel_->setEnabled(true);
  show();
}

void PredictionProgress::setProgress(int done, int total, double eta_seconds) {
  bar_->setRange(0, total);
  bar_->setValue(done);
  if (eta_seconds >= 0.0) eta_->setText(etaDescription(eta_seconds));
}

void PredictionProgress::end() { hide(); }

int PredictionProgress::value() const { return bar_->value(); }

QString PredictionProgress::etaText() const { return eta_->text(); }

}  // namespace lps

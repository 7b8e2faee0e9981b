#pragma once
// Status-bar piece of a running prediction: a progress bar over the scans, the time left, and
// a Cancel button. Hidden while nothing runs.

#include <QWidget>

class QLabel;
class QProgressBar;
class QToolButton;

namespace lps {

class PredictionProgress : public QWidget {
  Q_OBJECT
 public:
  explicit PredictionProgress(QWidget* parent = nullptr);

  void begin(const QString& what, int total);
  void setProgress(int done, int total, double eta_seconds);
  void end();
  int value() const;
  QString etaText() const;
  QToolButton* cancelButton() const { return cancel_; }

 signals:
  void cancelRequested();

 private:
  QLabel* what_;
  QProgressBar* bar_;
  QLabel* eta_;
  QToolButton* cancel_;
};

// "12 s left", "3 min 05 s left"; empty when unknown (negative).
QString etaDescription(double seconds);

}  // namespace lps

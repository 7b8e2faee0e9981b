#pragma once
// Border IoU per thing class as bars, the prediction and (when loaded) the baseline side by side.

#include <QStringList>
#include <QWidget>
#include <vector>

namespace lps {

class BorderIoUChart : public QWidget {
  Q_OBJECT
 public:
  explicit BorderIoUChart(QWidget* parent = nullptr);

  // `baseline` empty when there is none; values in [0, 1].
  void setValues(const QStringList& classes, const std::vector<double>& prediction,
                 const std::vector<double>& baseline);
  const std::vector<double>& prediction() const { return prediction_; }
  const std::vector<double>& baseline() const { return baseline_; }
  QSize sizeHint() const override { return QSize(420, 260); }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QStringList classes_;
  std::vector<double> prediction_, baseline_;
};

}  // namespace lps

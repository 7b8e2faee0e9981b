#pragma once
// The confusion matrix as a heat map: one cell per (predicted class, GT class), shaded by the
// share of the GT class's points that went to the predicted class, so rare classes show as
// clearly as frequent ones. Rows are predictions, columns ground truth, as in the CSV.

#include <QStringList>
#include <QWidget>
#include <cstdint>
#include <vector>

namespace lps {

class ConfusionHeatMap : public QWidget {
  Q_OBJECT
 public:
  explicit ConfusionHeatMap(QWidget* parent = nullptr);

  // `counts[pred * k + gt]`, k = names.size().
  void setMatrix(const QStringList& names, const std::vector<int64_t>& counts);
  int classCount() const { return names_.size(); }
  // Share of GT class `gt`'s points predicted as `pred`; 0 when the class has none.
  double share(int pred, int gt) const;
  QSize sizeHint() const override { return QSize(420, 420); }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QStringList names_;
  std::vector<int64_t> counts_;
  std::vector<int64_t> column_totals_;
};

}  // namespace lps

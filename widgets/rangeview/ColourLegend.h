#pragma once
// The key under the range image: class swatches for label modes, a ramp for scalar modes.

#include <QColor>
#include <QString>
#include <QWidget>
#include <vector>

namespace lps {

class ColourLegend : public QWidget {
  Q_OBJECT
 public:
  struct Entry {
    QColor colour;
    QString label;
  };
  explicit ColourLegend(QWidget* parent = nullptr);

  void showEntries(std::vector<Entry> entries);
  // A ramp from `low` to `high` drawn with `stops` colours, evenly spaced.
  void showRamp(std::vector<QColor> stops, QString low, QString high);
  const std::vector<Entry>& entries() const { return entries_; }
  bool showsRamp() const { return !ramp_.empty(); }

  QSize sizeHint() const override { return QSize(600, 22); }
  QSize minimumSizeHint() const override { return QSize(100, 22); }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<Entry> entries_;
  std::vector<QColor> ramp_;
  QString low_, high_;
};

}  // namespace lps

#pragma once
// Dock with the filters an annotator uses while editing: hide the ground below a height, limit
// the range, show only unlabelled points. The class panel hides whole classes.

#include <QDockWidget>

#include "model/viewing/EditFilters.h"

class QCheckBox;
class QDoubleSpinBox;

namespace lps {

class EditFilterDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit EditFilterDock(QWidget* parent = nullptr);
  const EditFilters& filters() const { return filters_; }
  void setFilters(const EditFilters& filters);

 signals:
  void filtersChanged();

 private:
  void readControls();

  QCheckBox* below_;
  QDoubleSpinBox* height_;
  QDoubleSpinBox* range_;
  QCheckBox* unlabelled_;
  EditFilters filters_;
};

}  // namespace lps

#pragma once
// Dock listing the instances of the scan being edited (id, class, points, provenance, mean
// confidence when a model has run) with the instance operations: frame the camera on one,
// merge the selected ones, split one by 3D connectivity or by a plane, delete one. It only
// reports requests; the window runs them on the document. It also holds the minimum instance
// size that splitting by gaps and accepting predictions respect (default 20 points; smaller
// pieces join the nearest instance of their class or become unlabelled).

#include <QDockWidget>
#include <vector>

#include "model/annotation/InstanceIds.h"
#include "model/annotation/SmallInstances.h"
#include "model/schema/LabelSchema.h"

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QTreeWidget;

namespace lps {

class InstancePanelDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit InstancePanelDock(QWidget* parent = nullptr);

  void setSchema(const LabelSchema& schema) { schema_ = schema; }
  // `confidence` per point, empty when unknown.
  void setInstances(const PanopticLabels& labels, const std::vector<Provenance>& provenance,
                    const std::vector<float>& confidence);
  void clear();
  int rowCount() const;
  InstanceRef instanceAt(int row) const;
  QString cellText(int row, int column) const;
  std::vector<InstanceRef> selectedInstances() const;
  void selectInstances(const std::vector<InstanceRef>& instances);
  float splitDistance() const;
  MinimumInstanceSize minimumInstanceSize() const;
  void setMinimumInstanceSize(const MinimumInstanceSize& size);

 signals:
  void instanceActivated(lps::InstanceRef instance);  // current row changed
  void frameRequested(lps::InstanceRef instance);
  void mergeRequested(std::vector<lps::InstanceRef> instances);
  void splitRequested(lps::InstanceRef instance, float distance);
  void planeSplitRequested(lps::InstanceRef instance);
  void deleteRequested(lps::InstanceRef instance);

 private:
  std::vector<InstanceRef> chosen() const;

  QTreeWidget* list_;
  QDoubleSpinBox* distance_;
  QSpinBox* min_points_;
  QComboBox* small_rule_;
  LabelSchema schema_;
  std::vector<InstanceRef> rows_;
};

}  // namespace lps

#pragma once
// Dock listing the schema's classes with their colour and point count in the current scan, a
// show/hide check box per class and a "hide ground" switch. It edits a ClassVisibility and says
// when it changed.

#include <QDockWidget>
#include <cstdint>
#include <map>

#include "model/schema/LabelSchema.h"
#include "model/viewing/ClassVisibility.h"

class QCheckBox;
class QTreeWidget;
class QTreeWidgetItem;

namespace lps {

class ClassPanelDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit ClassPanelDock(QWidget* parent = nullptr);

  void setSchema(const LabelSchema& schema);
  // Points per raw class of the current scan; an empty map when the scan has no labels.
  void setCounts(const std::map<uint32_t, std::size_t>& counts);
  const ClassVisibility& visibility() const { return visibility_; }

  void setClassVisible(uint32_t raw, bool visible);
  void setGroundHidden(bool hidden);
  void showAll();
  QString countText(uint32_t raw) const;

 signals:
  void visibilityChanged();

 private:
  QTreeWidget* list_;
  QCheckBox* hide_ground_;
  std::map<uint32_t, QTreeWidgetItem*> items_;
  ClassVisibility visibility_;
};

}  // namespace lps

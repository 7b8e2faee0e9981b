#pragma once
// Dock listing the sequences and scans of the open catalogue with each scan's status, with
// previous/next buttons and a jump-to-index box. It only reports what the user asks for; the
// window decides what is shown.

#include <QDockWidget>
#include <cstddef>
#include <vector>

#include "model/viewing/ScanCatalogue.h"

class QSpinBox;
class QTreeWidget;
class QTreeWidgetItem;
class QLabel;

namespace lps {

class ScanNavigatorDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit ScanNavigatorDock(QWidget* parent = nullptr);

  void setCatalogue(const ScanCatalogue& catalogue);
  void setCurrent(std::size_t index);
  void setStatus(std::size_t index, ScanStatus status);
  int current() const { return current_; }
  int scanCount() const { return static_cast<int>(items_.size()); }
  QString statusText(std::size_t index) const;

 signals:
  void scanRequested(int index);

 private:
  QTreeWidget* tree_;
  QSpinBox* jump_;
  QLabel* position_;
  std::vector<QTreeWidgetItem*> items_;
  int current_ = -1;
};

}  // namespace lps

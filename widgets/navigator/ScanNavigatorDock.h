#pragma once
// Dock listing the sequences and scans of the open catalogue with each scan's marks (labelled,
// predicted, edited and not saved, saved: ScanState) side by side in one compact column, with
// previous/next buttons and a jump-to-index box. It only reports what the user asks for; the
// window decides what is shown.

#include <QDockWidget>
#include <QFont>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "model/viewing/ScanCatalogue.h"

class QComboBox;
class QLineEdit;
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
  void setState(std::size_t index, const ScanState& state);
  int current() const { return current_; }
  int scanCount() const { return static_cast<int>(items_.size()); }
  // The scan's marks in words (the status cell's tooltip): "labelled, predicted".
  QString statusText(std::size_t index) const;
  // The project database's columns: review state and assignee of a scan, and per sequence
  // "approved A of N" on its row.
  void setReview(std::size_t index, const QString& state, const QString& assignee);
  void setSequenceProgress(const std::string& sequence, int approved, int total);
  QString reviewText(std::size_t index) const;
  QString assigneeText(std::size_t index) const;
  QString sequenceProgressText(const std::string& sequence) const;
  // Shows only scans in review state `state` (a reviewStateLabel, empty: any) whose assignee
  // contains `assignee` (empty: anyone). The filter row under the tree sets the same.
  void setReviewFilter(const QString& state, const QString& assignee);
  bool isScanHidden(std::size_t index) const;

 signals:
  void scanRequested(int index);

 private:
  QTreeWidget* tree_;
  void applyReviewFilter();
  QSpinBox* jump_;
  QComboBox* state_filter_;
  QLineEdit* assignee_filter_;
  QLabel* position_;
  QFont marks_font_;  // fixed pitch: the marks line up from row to row
  std::vector<QTreeWidgetItem*> items_;
  std::map<std::string, QTreeWidgetItem*> sequence_items_;
  int current_ = -1;
};

}  // namespace lps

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

class QAction;
class QComboBox;
class QProgressBar;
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
  // The project database's columns: review state and assignee of a scan (the reviewer in its
  // tooltip), and on each sequence's row a progress bar: the share approved, with the number
  // labelled (labelled, in review or approved) in its text.
  void setReview(std::size_t index, const QString& state, const QString& assignee,
                 const QString& reviewer = {});
  struct SequenceProgress {
    int approved = 0;
    int labelled = 0;  // labelled, in review or approved
    int total = 0;
  };
  void setSequenceProgress(const std::string& sequence, const SequenceProgress& progress);
  QString reviewText(std::size_t index) const;
  QString assigneeText(std::size_t index) const;
  QString reviewerText(std::size_t index) const;
  // "approved A of N, labelled L" (the bar's text); empty before any progress was set.
  QString sequenceProgressText(const std::string& sequence) const;
  const QProgressBar* sequenceProgressBar(const std::string& sequence) const;
  // Scans selected in the tree (several with Shift / Ctrl; a sequence row stands for all its
  // scans), ascending; the scan on screen when nothing else is selected.
  std::vector<std::size_t> selectedScans() const;
  void selectScans(const std::vector<std::size_t>& indices);
  // Adds `action` to the tree's context menu (it acts on selectedScans()).
  void addScanAction(QAction* action);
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
  std::map<std::string, QProgressBar*> progress_bars_;
  int current_ = -1;
};

}  // namespace lps

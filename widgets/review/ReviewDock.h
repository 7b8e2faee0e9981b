#pragma once
// The failure-review dock: opens ground truth plus one or two prediction folders (a
// model/review ReviewSession, scored off the UI thread), shows the per-scan table (sortable; a
// click opens the scan in the main window), the per-class table, the confusion heat map (a click
// on a cell selects its points) and the border IoU bars. While "Error map" is on, the scans of
// the review are shown in the window's Review colour mode (the improvement/error map: wrong red,
// fixed by the prediction over the baseline blue), set through StudioHost::setColourMode like
// any other mode, so the views, legend and Colour-by actions agree. Exports CSV and a PNG.

#include <QDockWidget>
#include <QFutureWatcher>
#include <atomic>
#include <memory>
#include <vector>

#include "model/review/ReviewSession.h"
#include "model/viewing/ColourMode.h"

class QAction;
class QMenu;
class QCheckBox;
class QComboBox;
class QDialog;
class QVBoxLayout;
class QLabel;
class QTableWidget;
class QTabWidget;

namespace lps {

class BorderIoUChart;
class ConfusionHeatMap;
class StudioHost;

class ReviewDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit ReviewDock(StudioHost* window);
  ~ReviewDock() override;

  // Adds the dock to the window and its entries to `review_menu` (the window's Review menu).
  static ReviewDock* install(StudioHost* window, QMenu* review_menu);

  // Scores the review in a worker thread; reviewReady or reviewFailed follow.
  void openReview(const ReviewOptions& options);
  bool isBusy() const;
  const ReviewSession* session() const { return session_.get(); }

  // Shows review scan `index` in the main window (opening the dataset when needed).
  void openScan(int index);
  void setErrorMapShown(bool shown);
  bool errorMapShown() const;
  // The error map last attached to the window, and for which review scan (-1 none).
  const PointErrorMap& shownErrorMap() const;
  int shownErrorMapScan() const { return shown_map_scan_; }

  // What the confusion matrix covers: every scan of the review, or the scan on screen.
  enum class ConfusionScope { kAllScans, kScanOnScreen };
  void setConfusionScope(ConfusionScope scope);
  ConfusionScope confusionScope() const;
  // Selects the points of confusion cell (row = GT class, column = predicted class) in the
  // views: on the scan on screen when it has some, else the first covered scan that has some
  // (opened first). The result line names how many points lie in which scans.
  void selectConfusionCell(int row, int column);
  // Moves the matrix (with its switches) into a resizable window of its own, sized to show it
  // whole; it returns to the tab when that window closes.
  QDialog* showConfusionWindow();
  QLabel* confusionResult() const { return confusion_result_; }
  QCheckBox* confusionNormalised() const { return confusion_normalised_; }

  bool exportCsv(const QString& path);
  bool exportViewsPng(const QString& path);

  QTableWidget* scanTable() const { return scan_table_; }
  QTableWidget* classTable() const { return class_table_; }
  ConfusionHeatMap* confusionMap() const { return confusion_; }
  BorderIoUChart* borderChart() const { return border_; }
  // Where its file dialogs start: the open dataset's folder (else the working directory).
  QString startFolder() const;

 signals:
  void reviewReady();
  void reviewFailed(const QString& message);
  void errorMapApplied(int review_index);
  // The points of a confusion cell are selected in the views, on review scan `review_index`.
  void confusionCellSelected(int review_index, int row, int column, qulonglong points);

 private:
  using Outcome = std::shared_ptr<Result<ReviewSession>>;
  void chooseAndOpen();
  QWidget* makeConfusionTab();
  void onFinished();
  void fillTables();
  void onScanShown(int catalogue_index);
  void applyErrorMap(int review_index);
  void onColourModeChosen(ColourMode mode);
  void onErrorMapToggled(bool on);
  void showConfusion();
  // The review scan on screen, -1 when the window shows none of the review's scans.
  int reviewScanOnScreen() const;
  bool selectCellOnScreen(int review_index, int row, int column);

  StudioHost* window_;
  std::unique_ptr<ReviewSession> session_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  QFutureWatcher<Outcome>* watcher_ = nullptr;
  std::shared_ptr<const PointErrorMap> shown_map_;
  int shown_map_scan_ = -1;
  ColourMode other_mode_ = ColourMode::kSemantic;  // given back when the error map goes off
  struct PendingCell {
    int scan = -1, row = -1, column = -1;
  } pending_cell_;  // selected once its scan shows

  QLabel* summary_ = nullptr;
  QCheckBox* error_map_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QTableWidget* scan_table_ = nullptr;
  QTableWidget* class_table_ = nullptr;
  ConfusionHeatMap* confusion_ = nullptr;
  QCheckBox* confusion_normalised_ = nullptr;
  QComboBox* confusion_scope_ = nullptr;
  QLabel* confusion_result_ = nullptr;
  QWidget* confusion_panel_ = nullptr;  // switches, matrix and result line: in the tab or window
  QVBoxLayout* confusion_tab_layout_ = nullptr;
  QDialog* confusion_window_ = nullptr;
  BorderIoUChart* border_ = nullptr;
};

}  // namespace lps

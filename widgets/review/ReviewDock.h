#pragma once
// The failure-review dock: opens ground truth plus one or two prediction folders (a
// model/review ReviewSession, scored off the UI thread), shows the per-scan table (sortable; a
// click opens the scan in the main window), the per-class table, the confusion heat map and the
// border IoU bars, and colours the views with the improvement/error map (wrong red, fixed by the
// prediction over the baseline blue) while "Error map" is on. Exports CSV and a PNG of the views.

#include <QDockWidget>
#include <QFutureWatcher>
#include <atomic>
#include <memory>
#include <vector>

#include "model/review/ReviewSession.h"

class QAction;
class QCheckBox;
class QLabel;
class QTableWidget;
class QTabWidget;

namespace lps {

class BorderIoUChart;
class ConfusionHeatMap;
class MainWindow;

class ReviewDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit ReviewDock(MainWindow* window);
  ~ReviewDock() override;

  // Adds the dock to the window and its entries to the window's Review menu.
  static ReviewDock* install(MainWindow* window);

  // Scores the review in a worker thread; reviewReady or reviewFailed follow.
  void openReview(const ReviewOptions& options);
  bool isBusy() const;
  const ReviewSession* session() const { return session_.get(); }

  // Shows review scan `index` in the main window (opening the dataset when needed).
  void openScan(int index);
  void setErrorMapShown(bool shown);
  bool errorMapShown() const;
  // The error map last painted on the views, and for which review scan (-1 none).
  const PointErrorMap& shownErrorMap() const { return shown_map_; }
  int shownErrorMapScan() const { return shown_map_scan_; }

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

 private:
  using Outcome = std::shared_ptr<Result<ReviewSession>>;
  void chooseAndOpen();
  void onFinished();
  void fillTables();
  void onScanShown(int catalogue_index);
  void applyErrorMap(int review_index);

  MainWindow* window_;
  std::unique_ptr<ReviewSession> session_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  QFutureWatcher<Outcome>* watcher_ = nullptr;
  PointErrorMap shown_map_;
  int shown_map_scan_ = -1;

  QLabel* summary_ = nullptr;
  QCheckBox* error_map_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QTableWidget* scan_table_ = nullptr;
  QTableWidget* class_table_ = nullptr;
  ConfusionHeatMap* confusion_ = nullptr;
  BorderIoUChart* border_ = nullptr;
};

}  // namespace lps

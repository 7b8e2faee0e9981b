#pragma once
// The pseudo-label curation dock: opens a set written by `lps pseudo generate` (and the set's
// scans in the main window), lists each scan's candidates (class, score, points, mean
// confidence, decision, outcome), moves the score, P_limit and softmax thresholds with sliders
// while the views show the curated labels live, takes accept/reject decisions per instance and
// per scan, takes the window's labels of a scan as hand edits, and exports the curated set off
// the UI thread (model/curation).

#include <QDockWidget>
#include <QFutureWatcher>
#include <memory>
#include <optional>

#include "model/curation/CuratedSetExport.h"
#include "model/curation/CurationSession.h"

class QLabel;
class QMenu;
class QSlider;
class QTableWidget;
class QListWidget;

namespace lps {

class StudioHost;

class CurationDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit CurationDock(StudioHost* window);
  ~CurationDock() override;

  // Adds the dock to the window and its entries to `review_menu` (the window's Review menu).
  static CurationDock* install(StudioHost* window, QMenu* review_menu);

  // Reads the set and opens its scans in the main window; false (reported) when it cannot.
  bool openSet(const QString& root);
  CurationSession* session() const { return session_.get(); }

  // The scan whose candidates are listed and previewed; shown in the main window.
  void selectScan(int index);
  int currentScan() const { return current_; }
  const CuratedScan* currentPreview() const { return preview_ ? &*preview_ : nullptr; }

  void setThresholds(const CurationThresholds& thresholds);  // moves the sliders
  CurationThresholds sliderThresholds() const;
  // Decision for the candidate in `row` of the candidate table (table order = table file order).
  void decideInstance(int row, InstanceDecision decision);
  void decideScan(ScanDecision decision);
  void decideAllInstances(InstanceDecision decision);
  // The labels the main window holds for the current scan become its hand edits.
  bool takeWindowLabelsAsEdit();

  // Exports in a worker thread; exportFinished follows.
  void exportTo(const QString& folder);
  bool isExporting() const;

  QSlider* scoreSlider() const { return score_; }
  QSlider* pLimitSlider() const { return p_limit_; }
  QSlider* softmaxSlider() const { return softmax_; }
  QTableWidget* candidateTable() const { return candidates_; }
  QListWidget* scanList() const { return scans_; }

 signals:
  void previewUpdated();
  void exportFinished(bool ok, const QString& message);

 private:
  using Outcome = std::shared_ptr<Result<CuratedSetReport>>;
  void chooseAndOpen();
  void chooseAndExport();
  void onSlidersMoved();
  void refreshPreview();
  void fillCandidates();
  void refreshScanItem(int index);
  void colourViews();
  void onScanShown(int catalogue_index);

  StudioHost* window_;
  std::unique_ptr<CurationSession> session_;
  int current_ = -1;
  std::optional<PseudoScanInputs> inputs_;  // of the current scan, kept while sliders move
  std::optional<CuratedScan> preview_;
  QFutureWatcher<Outcome>* watcher_ = nullptr;

  QLabel* summary_ = nullptr;
  QListWidget* scans_ = nullptr;
  QTableWidget* candidates_ = nullptr;
  QSlider* score_ = nullptr;
  QSlider* p_limit_ = nullptr;
  QSlider* softmax_ = nullptr;
  QLabel* score_value_ = nullptr;
  QLabel* p_limit_value_ = nullptr;
  QLabel* softmax_value_ = nullptr;
};

}  // namespace lps

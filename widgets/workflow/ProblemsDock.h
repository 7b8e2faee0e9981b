#pragma once
// The Problems dock: the consistency checks (model/workflow) of the scan on screen, re-run off
// the UI thread shortly after every edit, plus the sequence checks against the labelled scan
// before it. A click on a problem selects its points and frames them in the 3D view; "Fix"
// applies the problem's quick fix, where one is obvious, as one undo step.

#include <QDockWidget>
#include <QFutureWatcher>
#include <memory>
#include <vector>

#include "model/workflow/ConsistencyOptions.h"
#include "model/workflow/ConsistencyProblem.h"

class QLabel;
class QMenu;
class QPushButton;
class QTableWidget;
class QTimer;

namespace lps {

class StudioHost;

class ProblemsDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit ProblemsDock(StudioHost* window);
  ~ProblemsDock() override;

  // Adds the dock (hidden) and its toggle to `menu` (F9 shows it).
  static ProblemsDock* install(StudioHost* window, QMenu* menu);
  static ProblemsDock* of(StudioHost* window);  // the installed one, or null

  void setOptions(const ConsistencyOptions& options);
  const ConsistencyOptions& options() const { return options_; }
  // Checks the open document again (off the UI thread); problemsUpdated follows.
  void refresh();
  // True while a check runs or waits to run; tests wait for false.
  bool isChecking() const;
  const std::vector<ConsistencyProblem>& problems() const { return problems_; }
  QTableWidget* table() const { return table_; }

  // Selects and frames problem `row`'s points.
  void showProblem(int row);
  // Applies problem `row`'s quick fix; false when it has none or the edit failed.
  bool applyFix(int row);
  QString fixName(int row) const;  // empty when the problem has no quick fix

 signals:
  void problemsUpdated();

 private:
  struct Outcome;
  void startCheck();
  void onChecked();
  void fillTable();
  void updateFixButton();

  StudioHost* window_;
  ConsistencyOptions options_;
  std::vector<ConsistencyProblem> problems_;
  uint64_t checked_revision_ = 0;
  QTimer* debounce_ = nullptr;
  QFutureWatcher<std::shared_ptr<Outcome>>* watcher_ = nullptr;
  bool pending_ = false;  // an edit arrived while a check ran
  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPushButton* fix_ = nullptr;
};

}  // namespace lps

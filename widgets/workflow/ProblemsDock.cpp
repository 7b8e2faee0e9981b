#include "widgets/workflow/ProblemsDock.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

#include "model/io/SemanticKittiDataset.h"
#include "model/schema/LabelSchema.h"
#include "model/workflow/DatasetConsistency.h"
#include "model/workflow/QuickFix.h"
#include "model/workflow/ScanConsistency.h"
#include "widgets/cloudview/CameraFraming.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/window/StudioHost.h"

namespace lps {

// What a check started from: the scan is held so that it outlives a scan switch.
struct ProblemsDock::Outcome {
  ViewedScanPtr scan;
  uint64_t revision = 0;
  std::vector<ConsistencyProblem> problems;
  QString warning;  // the sequence checks could not run (the previous scan did not load)
};

namespace {

enum Column { kKind, kPoints, kInstance, kClass, kDetail, kColumns };

// Debounce after an edit: a brush stroke sends many changes, one check is enough.
constexpr int kRecheckDelayMs = 300;

}  // namespace

ProblemsDock::ProblemsDock(StudioHost* window)
    : QDockWidget(tr("Problems"), window), window_(window) {
  setObjectName("ProblemsDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  summary_ = new QLabel(tr("No scan open"), body);
  summary_->setWordWrap(true);
  table_ = new QTableWidget(0, kColumns, body);
  table_->setHorizontalHeaderLabels(
      {tr("Kind"), tr("Points"), tr("Instance"), tr("Class"), tr("Detail")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  auto* buttons = new QHBoxLayout;
  auto* recheck = new QPushButton(tr("Check again"), body);
  fix_ = new QPushButton(tr("Fix"), body);
  fix_->setObjectName("ProblemsFixButton");
  fix_->setEnabled(false);
  buttons->addWidget(recheck);
  buttons->addWidget(fix_);
  buttons->addStretch(1);
  layout->addWidget(summary_);
  layout->addWidget(table_, 1);
  layout->addLayout(buttons);
  setWidget(body);

  debounce_ = new QTimer(this);
  debounce_->setSingleShot(true);
  debounce_->setInterval(kRecheckDelayMs);
  connect(debounce_, &QTimer::timeout, this, &ProblemsDock::startCheck);
  watcher_ = new QFutureWatcher<std::shared_ptr<Outcome>>(this);
  connect(watcher_, &QFutureWatcherBase::finished, this, &ProblemsDock::onChecked);
  connect(recheck, &QPushButton::clicked, this, &ProblemsDock::refresh);
  connect(fix_, &QPushButton::clicked, this, [this] { applyFix(table_->currentRow()); });
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) { showProblem(row); });
  connect(table_, &QTableWidget::currentCellChanged, this, [this] { updateFixButton(); });

  AnnotationController* editing = window->editing();
  // A hidden dock checks nothing; showing it checks the open scan.
  connect(editing, &AnnotationController::documentOpened, this, [this] {
    if (isVisible()) refresh();
  });
  connect(editing, &AnnotationController::labelsChanged, this, [this] {
    if (isVisible()) debounce_->start();
  });
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (visible) refresh();
  });
  connect(editing, &AnnotationController::documentClosed, this, [this] {
    problems_.clear();
    fillTable();
    summary_->setText(tr("No scan open"));
  });
}

ProblemsDock::~ProblemsDock() { watcher_->waitForFinished(); }

ProblemsDock* ProblemsDock::install(StudioHost* window, QMenu* menu) {
  auto* dock = new ProblemsDock(window);
  window->addDockWidget(Qt::BottomDockWidgetArea, dock);
  dock->hide();
  QAction* toggle = dock->toggleViewAction();
  toggle->setText(tr("&Problems (consistency checks)"));
  toggle->setShortcut(QKeySequence(Qt::Key_F9));
  menu->addAction(toggle);
  return dock;
}

ProblemsDock* ProblemsDock::of(StudioHost* window) {
  return window->findChild<ProblemsDock*>("ProblemsDock");
}

void ProblemsDock::setOptions(const ConsistencyOptions& options) {
  options_ = options;
  refresh();
}

void ProblemsDock::refresh() {
  debounce_->stop();
  startCheck();
}

bool ProblemsDock::isChecking() const {
  return watcher_->isRunning() || debounce_->isActive() || pending_;
}

void ProblemsDock::startCheck() {
  const AnnotationDocument* doc = window_->editing()->document();
  const ViewedScanPtr scan = window_->editing()->scan();
  if (!doc || !scan) return;
  if (watcher_->isRunning()) {
    pending_ = true;  // checked again when this one finishes
    return;
  }
  pending_ = false;
  auto outcome = std::make_shared<Outcome>();
  outcome->scan = scan;
  outcome->revision = doc->revision();
  const PanopticLabels labels = doc->labels();
  const LabelSchema schema = doc->schema();
  const ConsistencyOptions options = options_;
  const std::string dataset_root =
      window_->catalogue() && window_->catalogue()->isDataset() ? window_->catalogue()->path() : "";
  watcher_->setFuture(QtConcurrent::run([=]() {
    const ScanEntry& entry = outcome->scan->entry;
    const std::string name = entry.sequence.empty() ? "" : scanName(entry);
    outcome->problems = checkScanLabels(outcome->scan->scan, labels, schema, options, name);
    if (!dataset_root.empty() && !entry.sequence.empty()) {
      auto dataset = SemanticKittiDataset::open(dataset_root, {entry.sequence});
      auto found = dataset ? checkAgainstPreviousScan(*dataset, entry, outcome->scan->scan, labels,
                                                      schema, options)
                           : Result<std::vector<ConsistencyProblem>>(dataset.error());
      if (found) {
        for (auto& p : *found) outcome->problems.push_back(std::move(p));
      } else {
        outcome->warning = QString::fromStdString(found.message());
      }
    }
    return outcome;
  }));
}

void ProblemsDock::onChecked() {
  const std::shared_ptr<Outcome> outcome = watcher_->result();
  const AnnotationDocument* doc = window_->editing()->document();
  const bool current = doc && outcome->scan == window_->editing()->scan();
  if (current) {
    problems_ = outcome->problems;
    checked_revision_ = outcome->revision;
    fillTable();
    QString text = problems_.empty() ? tr("No problems in this scan")
                                     : tr("%n problem(s) in this scan", "", int(problems_.size()));
    if (!outcome->warning.isEmpty())
      text += tr(" (sequence checks skipped: %1)").arg(outcome->warning);
    summary_->setText(text);
  }
  // Labels that changed meanwhile (or another scan) are checked again.
  if (pending_ || (doc && (!current || doc->revision() != checked_revision_))) {
    pending_ = false;
    startCheck();
    return;
  }
  emit problemsUpdated();
}

void ProblemsDock::fillTable() {
  const LabelSchema& schema = window_->schema();
  table_->setRowCount(static_cast<int>(problems_.size()));
  for (int row = 0; row < table_->rowCount(); ++row) {
    const ConsistencyProblem& p = problems_[static_cast<std::size_t>(row)];
    const QString cls = p.semantic ? QString::fromStdString(schema.knowsRaw(*p.semantic)
                                                                ? schema.rawName(*p.semantic)
                                                                : std::to_string(*p.semantic))
                                   : QString();
    const QString cells[kColumns] = {QString(problemKindName(p.kind)),
                                     QString::number(p.points.size()),
                                     p.instance ? QString::number(p.instance) : QString(), cls,
                                     QString::fromStdString(p.detail)};
    for (int c = 0; c < kColumns; ++c) table_->setItem(row, c, new QTableWidgetItem(cells[c]));
  }
  table_->resizeColumnsToContents();
  updateFixButton();
}

void ProblemsDock::showProblem(int row) {
  if (row < 0 || row >= static_cast<int>(problems_.size())) return;
  const AnnotationDocument* doc = window_->editing()->document();
  if (!doc) return;
  const ConsistencyProblem& p = problems_[static_cast<std::size_t>(row)];
  std::vector<int32_t> points(p.points.begin(), p.points.end());
  window_->selection()->selectPoints(std::move(points));
  framePoints(window_->cloudView(), doc->scan(), p.points);
  updateFixButton();
}

QString ProblemsDock::fixName(int row) const {
  const AnnotationDocument* doc = window_->editing()->document();
  if (!doc || row < 0 || row >= static_cast<int>(problems_.size())) return {};
  const auto fix = quickFixFor(*doc, problems_[static_cast<std::size_t>(row)], options_);
  return fix ? QString::fromStdString(fix->name) : QString();
}

bool ProblemsDock::applyFix(int row) {
  AnnotationDocument* doc = window_->editing()->document();
  if (!doc || row < 0 || row >= static_cast<int>(problems_.size())) return false;
  if (doc->revision() != checked_revision_) return false;  // the list is stale: wait for it
  const auto fix = quickFixFor(*doc, problems_[static_cast<std::size_t>(row)], options_);
  if (!fix) return false;
  return window_->editing()->check(fix->apply(*doc));  // the edit triggers a re-check
}

void ProblemsDock::updateFixButton() {
  const QString name = fixName(table_->currentRow());
  fix_->setEnabled(!name.isEmpty());
  fix_->setText(name.isEmpty() ? tr("Fix") : tr("Fix: %1").arg(name));
}

}  // namespace lps

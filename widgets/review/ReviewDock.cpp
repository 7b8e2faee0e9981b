#include "widgets/review/ReviewDock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>
#include <filesystem>

#include "model/review/ReviewCsv.h"
#include "model/schema/LabelSchema.h"
#include "model/viewing/ColourMode.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/review/BorderIoUChart.h"
#include "widgets/review/ConfusionHeatMap.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/window/StudioHost.h"

namespace lps {
namespace {

QTableWidgetItem* numberItem(double value) {
  auto* item = new QTableWidgetItem;
  // Display role holds the number, so sorting is numeric; shown in percent like `lps eval`.
  item->setData(Qt::DisplayRole, std::round(value * 10000.0) / 100.0);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

QTableWidgetItem* textItem(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

QTableWidget* makeTable(QWidget* parent, const QString& name) {
  auto* table = new QTableWidget(parent);
  table->setObjectName(name);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->setSelectionMode(QAbstractItemView::SingleSelection);
  table->verticalHeader()->setVisible(false);
  return table;
}

bool samePath(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec) && !ec;
}

}  // namespace

ReviewDock::ReviewDock(StudioHost* window) : QDockWidget(tr("Review"), window), window_(window) {
  setObjectName("ReviewDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  summary_ = new QLabel(tr("Review -> Open review (GT + predictions)..."), body);
  summary_->setObjectName("ReviewSummary");
  summary_->setWordWrap(true);
  error_map_ = new QCheckBox(tr("Error map (wrong red, fixed over the baseline blue)"), body);
  error_map_->setObjectName("ReviewErrorMap");
  error_map_->setChecked(true);
  tabs_ = new QTabWidget(body);
  scan_table_ = makeTable(tabs_, "ReviewScanTable");
  class_table_ = makeTable(tabs_, "ReviewClassTable");
  border_ = new BorderIoUChart(tabs_);
  tabs_->addTab(scan_table_, tr("Scans"));
  tabs_->addTab(class_table_, tr("Classes"));
  tabs_->addTab(makeConfusionTab(), tr("Confusion"));
  tabs_->addTab(border_, tr("Border IoU"));
  layout->addWidget(summary_);
  layout->addWidget(error_map_);
  layout->addWidget(tabs_);
  setWidget(body);

  watcher_ = new QFutureWatcher<Outcome>(this);
  connect(watcher_, &QFutureWatcher<Outcome>::finished, this, &ReviewDock::onFinished);
  connect(scan_table_, &QTableWidget::cellClicked, this, [this](int row, int) {
    if (QTableWidgetItem* item = scan_table_->item(row, 0))
      openScan(item->data(Qt::UserRole).toInt());
  });
  connect(error_map_, &QCheckBox::toggled, this, &ReviewDock::onErrorMapToggled);
  connect(window_, &StudioHost::scanShown, this, &ReviewDock::onScanShown);
  connect(window_, &StudioHost::colourModeChosen, this, &ReviewDock::onColourModeChosen);
}

QWidget* ReviewDock::makeConfusionTab() {
  auto* tab = new QWidget(tabs_);
  confusion_tab_layout_ = new QVBoxLayout(tab);
  confusion_panel_ = new QWidget(tab);
  auto* layout = new QVBoxLayout(confusion_panel_);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* controls = new QHBoxLayout;
  confusion_normalised_ =
      new QCheckBox(tr("Shares per GT class (rows sum to 1)"), confusion_panel_);
  confusion_normalised_->setObjectName("ReviewConfusionNormalised");
  confusion_normalised_->setChecked(true);
  confusion_scope_ = new QComboBox(confusion_panel_);
  confusion_scope_->setObjectName("ReviewConfusionScope");
  confusion_scope_->addItems({tr("All scans of the review"), tr("Scan on screen")});
  controls->addWidget(confusion_normalised_);
  controls->addWidget(confusion_scope_);
  controls->addStretch(1);
  confusion_ = new ConfusionHeatMap(confusion_panel_);
  auto* scroll = new QScrollArea(confusion_panel_);
  scroll->setObjectName("ReviewConfusionScroll");
  scroll->setWidgetResizable(true);
  scroll->setWidget(confusion_);
  confusion_result_ = new QLabel(tr("Click a cell to select its points."), confusion_panel_);
  confusion_result_->setObjectName("ReviewConfusionResult");
  confusion_result_->setWordWrap(true);
  confusion_result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // Two lines, whatever the nested layouts make of the wrapped label's height.
  confusion_result_->setMinimumHeight(2 * confusion_result_->fontMetrics().lineSpacing() + 4);
  layout->addLayout(controls);
  layout->addWidget(scroll, 1);
  layout->addWidget(confusion_result_);

  // The dock is narrow: the matrix gets a window of its own on demand, the same panel moved
  // there (one state), and back into the tab when that window closes.
  auto* own_window = new QPushButton(tr("Matrix in its own window"), tab);
  own_window->setObjectName("ReviewConfusionOwnWindow");
  connect(own_window, &QPushButton::clicked, this, &ReviewDock::showConfusionWindow);
  confusion_tab_layout_->addWidget(own_window, 0, Qt::AlignRight);
  confusion_tab_layout_->addWidget(confusion_panel_, 1);

  connect(confusion_normalised_, &QCheckBox::toggled, confusion_, &ConfusionHeatMap::setNormalised);
  connect(confusion_scope_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &ReviewDock::showConfusion);
  connect(confusion_, &ConfusionHeatMap::cellClicked, this, &ReviewDock::selectConfusionCell);
  return tab;
}

QDialog* ReviewDock::showConfusionWindow() {
  if (!confusion_window_) {
    confusion_window_ = new QDialog(this, Qt::Window);
    confusion_window_->setObjectName("ReviewConfusionWindow");
    confusion_window_->setWindowTitle(tr("Confusion matrix (rows: ground truth)"));
    confusion_window_->setSizeGripEnabled(true);
    new QVBoxLayout(confusion_window_);
    connect(confusion_window_, &QDialog::finished, this, [this] {
      confusion_tab_layout_->addWidget(confusion_panel_, 1);
      confusion_panel_->show();
    });
  }
  if (confusion_panel_->parentWidget() != confusion_window_) {
    confusion_window_->layout()->addWidget(confusion_panel_);
    confusion_panel_->show();
  }
  // Room for the whole matrix at its preferred cell size, within the screen.
  QSize wanted = confusion_->sizeHint() + QSize(60, 160);
  if (const QScreen* screen = window_->screen()) {
    wanted = wanted.boundedTo(screen->availableGeometry().size() * 0.9);
  }
  confusion_window_->resize(wanted);
  confusion_window_->show();
  confusion_window_->raise();
  confusion_window_->activateWindow();
  return confusion_window_;
}

ReviewDock::~ReviewDock() {
  if (cancel_) *cancel_ = true;
  watcher_->waitForFinished();
}

ReviewDock* ReviewDock::install(StudioHost* window, QMenu* menu) {
  auto* dock = new ReviewDock(window);
  window->addDockWidget(Qt::RightDockWidgetArea, dock);
  dock->hide();
  menu->addAction(tr("Open &review (GT + predictions)..."), dock, &ReviewDock::chooseAndOpen);
  QAction* map = menu->addAction(tr("&Error map over the baseline"));
  map->setCheckable(true);
  map->setChecked(true);
  connect(map, &QAction::toggled, dock, &ReviewDock::setErrorMapShown);
  connect(dock->error_map_, &QCheckBox::toggled, map, &QAction::setChecked);
  QAction* matrix = menu->addAction(tr("Confusion &matrix window"), dock, [dock] {
    dock->show();
    dock->showConfusionWindow();
  });
  matrix->setObjectName("ReviewConfusionWindowAction");
  menu->addAction(tr("Export review &CSV..."), dock, [dock] {
    const QString file = QFileDialog::getSaveFileName(
        dock, tr("Export review"), dock->startFolder() + "/review.csv", tr("CSV (*.csv)"));
    if (!file.isEmpty()) dock->exportCsv(file);
  });
  menu->addAction(tr("Export &views as PNG..."), dock, [dock] {
    const QString file = QFileDialog::getSaveFileName(
        dock, tr("Export views"), dock->startFolder() + "/review.png", tr("PNG (*.png)"));
    if (!file.isEmpty()) dock->exportViewsPng(file);
  });
  menu->addAction(dock->toggleViewAction());
  menu->addSeparator();
  return dock;
}

QString ReviewDock::startFolder() const {
  // The dataset on screen, not the working directory the program was started in.
  const QString folder = window_->datasetFolder();
  return folder.isEmpty() ? QDir::currentPath() : folder;
}

void ReviewDock::chooseAndOpen() {
  const QString dataset =
      QFileDialog::getExistingDirectory(this, tr("Ground truth (DATASET)"), startFolder());
  if (dataset.isEmpty()) return;
  // Predictions usually sit beside the ground truth (DATASET/sequences/NN/predictions).
  const QString predictions = QFileDialog::getExistingDirectory(
      this, tr("Predictions (with sequences/NN/predictions)"), dataset);
  if (predictions.isEmpty()) return;
  const QString baseline = QFileDialog::getExistingDirectory(
      this, tr("Baseline predictions (optional: cancel for none)"), predictions);
  openReview(ReviewOptions()
                 .datasetPath(dataset.toStdString())
                 .predictionsPath(predictions.toStdString())
                 .baselinePath(baseline.toStdString()));
}

void ReviewDock::openReview(const ReviewOptions& options) {
  if (isBusy()) return;
  show();
  summary_->setText(tr("Scoring the review..."));
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  auto cancel = cancel_;
  const LabelSchema schema = window_->schema();
  watcher_->setFuture(QtConcurrent::run([options, schema, cancel]() -> Outcome {
    return std::make_shared<Result<ReviewSession>>(
        ReviewSession::open(options, schema, {}, cancel.get()));
  }));
}

bool ReviewDock::isBusy() const { return watcher_->isRunning(); }

void ReviewDock::onFinished() {
  const Outcome outcome = watcher_->result();
  if (!outcome || !*outcome) {
    const QString message =
        outcome ? QString::fromStdString(outcome->message()) : tr("review failed");
    summary_->setText(tr("Review failed: %1").arg(message));
    emit reviewFailed(message);
    return;
  }
  session_ = std::make_unique<ReviewSession>(std::move(outcome->value()));
  shown_map_.reset();
  shown_map_scan_ = -1;
  pending_cell_ = PendingCell();
  fillTables();
  // The scan on screen when the review opened gets its colours too (toggling the switch on
  // shows them).
  if (!error_map_->isChecked()) {
    error_map_->setChecked(true);
  } else if (window_->currentIndex() >= 0) {
    onScanShown(window_->currentIndex());
  }
  emit reviewReady();
}

void ReviewDock::fillTables() {
  const ReviewSession& s = *session_;
  const PanopticScores& scores = s.prediction().scores;
  QString text = tr("%1 scans: PQ %2, PQ th %3, PQ st %4, mIoU %5")
                     .arg(s.scans().size())
                     .arg(100 * scores.pq, 0, 'f', 1)
                     .arg(100 * scores.pq_things, 0, 'f', 1)
                     .arg(100 * scores.pq_stuff, 0, 'f', 1)
                     .arg(100 * scores.miou, 0, 'f', 1);
  if (s.baseline()) {
    text += tr("; baseline PQ %1").arg(100 * s.baseline()->scores.pq, 0, 'f', 1);
  }
  summary_->setText(text);

  const bool base = s.hasBaseline();
  QStringList scan_columns = {tr("scan"), tr("PQ"),          tr("PQ th"),   tr("PQ st"),
                              tr("mIoU"), tr("worst class"), tr("worst PQ")};
  if (base) scan_columns << tr("baseline PQ") << tr("PQ gain");
  scan_table_->setSortingEnabled(false);
  scan_table_->clear();
  scan_table_->setColumnCount(scan_columns.size());
  scan_table_->setHorizontalHeaderLabels(scan_columns);
  scan_table_->setRowCount(static_cast<int>(s.scans().size()));
  for (std::size_t i = 0; i < s.scans().size(); ++i) {
    const ReviewedScan& scan = s.scans()[i];
    const int row = static_cast<int>(i);
    auto* name = textItem(QString::fromStdString(scan.pair.sequence + "/" + scan.pair.frame));
    name->setData(Qt::UserRole, row);
    scan_table_->setItem(row, 0, name);
    scan_table_->setItem(row, 1, numberItem(scan.score.pq));
    scan_table_->setItem(row, 2, numberItem(scan.score.pq_things));
    scan_table_->setItem(row, 3, numberItem(scan.score.pq_stuff));
    scan_table_->setItem(row, 4, numberItem(scan.score.miou));
    scan_table_->setItem(row, 5, textItem(QString::fromStdString(scan.score.worst_class_name)));
    scan_table_->setItem(row, 6, numberItem(scan.score.worst_class_pq));
    if (base && scan.baseline_score) {
      scan_table_->setItem(row, 7, numberItem(scan.baseline_score->pq));
      scan_table_->setItem(row, 8, numberItem(scan.score.pq - scan.baseline_score->pq));
    }
  }
  scan_table_->setSortingEnabled(true);
  scan_table_->sortByColumn(1, Qt::AscendingOrder);  // worst first, as `lps eval --per-scan`

  QStringList class_columns = {tr("class"), tr("PQ"), tr("SQ"), tr("RQ"),        tr("IoU"),
                               tr("TP"),    tr("FP"), tr("FN"), tr("border IoU")};
  if (base) class_columns << tr("baseline PQ") << tr("baseline IoU");
  class_table_->setSortingEnabled(false);
  class_table_->clear();
  class_table_->setColumnCount(class_columns.size());
  class_table_->setHorizontalHeaderLabels(class_columns);
  class_table_->setRowCount(static_cast<int>(scores.classes.size()));
  QStringList border_names;
  std::vector<double> border_pred, border_base;
  for (std::size_t c = 0; c < scores.classes.size(); ++c) {
    const ClassScores& cs = scores.classes[c];
    const int row = static_cast<int>(c);
    class_table_->setItem(row, 0, textItem(QString::fromStdString(cs.name)));
    class_table_->setItem(row, 1, numberItem(cs.pq));
    class_table_->setItem(row, 2, numberItem(cs.sq));
    class_table_->setItem(row, 3, numberItem(cs.rq));
    class_table_->setItem(row, 4, numberItem(cs.iou));
    for (int k = 0; k < 3; ++k) {
      auto* item = new QTableWidgetItem;
      item->setData(Qt::DisplayRole, static_cast<qlonglong>(k == 0   ? cs.tp
                                                            : k == 1 ? cs.fp
                                                                     : cs.fn));
      class_table_->setItem(row, 5 + k, item);
    }
    if (s.prediction().border && cs.thing) {
      for (const BorderClassIoU& b : s.prediction().border->classes) {
        if (b.learning_id != cs.learning_id) continue;
        class_table_->setItem(row, 8, numberItem(b.iou));
        border_names << QString::fromStdString(b.name);
        border_pred.push_back(b.iou);
      }
      if (s.baseline() && s.baseline()->border) {
        for (const BorderClassIoU& b : s.baseline()->border->classes) {
          if (b.learning_id == cs.learning_id) border_base.push_back(b.iou);
        }
      }
    }
    if (const ClassScores* b = base ? s.baseline()->scores.find(cs.learning_id) : nullptr) {
      class_table_->setItem(row, 9, numberItem(b->pq));
      class_table_->setItem(row, 10, numberItem(b->iou));
    }
  }
  class_table_->setSortingEnabled(true);
  showConfusion();
  border_->setValues(border_names, border_pred, border_base);
}

void ReviewDock::openScan(int index) {
  if (!session_ || index < 0 || index >= static_cast<int>(session_->scans().size())) return;
  const ReviewedScan& scan = session_->scans()[static_cast<std::size_t>(index)];
  const std::string& dataset = session_->options().dataset;
  const ScanCatalogue* catalogue = window_->catalogue();
  if (!catalogue || !samePath(catalogue->path(), dataset)) {
    if (!window_->openPath(QString::fromStdString(dataset))) return;
    catalogue = window_->catalogue();
  }
  const std::size_t at = catalogue->find(scan.pair.sequence, scan.pair.frame);
  if (at >= catalogue->size()) return;
  if (window_->currentIndex() == static_cast<int>(at) && window_->currentScan()) {
    onScanShown(static_cast<int>(at));
  } else {
    window_->showScan(static_cast<int>(at));
  }
}

void ReviewDock::setErrorMapShown(bool shown) { error_map_->setChecked(shown); }

bool ReviewDock::errorMapShown() const { return error_map_->isChecked(); }

const PointErrorMap& ReviewDock::shownErrorMap() const {
  static const PointErrorMap none;
  return shown_map_ ? *shown_map_ : none;
}

int ReviewDock::reviewScanOnScreen() const {
  const int at = window_->currentIndex();
  if (!session_ || !window_->catalogue() || at < 0 || !window_->currentScan()) return -1;
  if (!samePath(window_->catalogue()->path(), session_->options().dataset)) return -1;
  const ScanEntry& entry = window_->catalogue()->entry(static_cast<std::size_t>(at));
  return session_->find(entry.sequence, entry.frame);
}

void ReviewDock::onScanShown(int catalogue_index) {
  if (!session_ || catalogue_index < 0) return;
  const int index = reviewScanOnScreen();
  if (index < 0) {
    // Not a scan of this review: no map (a copy may come back from the window's cache).
    window_->attachReviewErrors(catalogue_index, nullptr);
    return;
  }
  applyErrorMap(index);
  if (confusionScope() == ConfusionScope::kScanOnScreen) showConfusion();
  if (pending_cell_.scan == index) {
    const PendingCell cell = pending_cell_;
    pending_cell_ = PendingCell();
    selectCellOnScreen(cell.scan, cell.row, cell.column);
  }
}

void ReviewDock::applyErrorMap(int review_index) {
  const ViewedScanPtr& viewed = window_->currentScan();
  if (!viewed) return;
  // The map stays attached to the scan on screen: only read it again for another scan.
  if (review_index != shown_map_scan_ || !shown_map_ || viewed->review_errors != shown_map_) {
    auto map = session_->errorMap(static_cast<std::size_t>(review_index));
    if (!map || map->points.size() != viewed->pointCount()) {
      summary_->setText(tr("Error map: %1")
                            .arg(map ? tr("point count differs from the scan")
                                     : QString::fromStdString(map.message())));
      return;
    }
    shown_map_ = std::make_shared<const PointErrorMap>(std::move(map.value()));
    shown_map_scan_ = review_index;
    window_->attachReviewErrors(window_->currentIndex(), shown_map_);
  }
  if (!error_map_->isChecked()) return;
  if (window_->colourMode() != ColourMode::kReview) other_mode_ = window_->colourMode();
  window_->setColourMode(ColourMode::kReview);
  emit errorMapApplied(review_index);
}

void ReviewDock::onErrorMapToggled(bool on) {
  if (on) {
    if (window_->currentIndex() >= 0) onScanShown(window_->currentIndex());
    return;
  }
  // Give the window its own colours back.
  if (window_->colourMode() != ColourMode::kReview) return;
  const ViewedScanPtr& viewed = window_->currentScan();
  window_->setColourMode(viewed && !colourModeAvailable(other_mode_, *viewed)
                             ? preferredColourMode(*viewed)
                             : other_mode_);
}

void ReviewDock::onColourModeChosen(ColourMode mode) {
  // The Colour-by actions and the error map switch are one choice: they agree while a review
  // is open.
  if (mode != ColourMode::kReview) other_mode_ = mode;
  if (!session_) return;
  const bool review = mode == ColourMode::kReview;
  if (error_map_->isChecked() != review) error_map_->setChecked(review);
}

void ReviewDock::setConfusionScope(ConfusionScope scope) {
  confusion_scope_->setCurrentIndex(scope == ConfusionScope::kAllScans ? 0 : 1);
}

ReviewDock::ConfusionScope ReviewDock::confusionScope() const {
  return confusion_scope_->currentIndex() == 1 ? ConfusionScope::kScanOnScreen
                                               : ConfusionScope::kAllScans;
}

void ReviewDock::showConfusion() {
  if (!session_) return;
  if (confusionScope() == ConfusionScope::kAllScans) {
    confusion_->setMatrix(session_->confusion());
    return;
  }
  const int index = reviewScanOnScreen();
  confusion_->setMatrix(index >= 0 ? session_->scans()[static_cast<std::size_t>(index)].confusion
                                   : emptyConfusion(session_->schema()));
  if (index < 0) confusion_result_->setText(tr("The scan on screen is not part of the review."));
}

void ReviewDock::selectConfusionCell(int row, int column) {
  const ConfusionMatrix& shown = confusion_->matrix();
  if (!session_ || row < 0 || column < 0 || row >= shown.rows() || column >= shown.columns()) {
    return;
  }
  confusion_->markCell(row, column);
  const QString pair = tr("GT %1 predicted as %2")
                           .arg(QString::fromStdString(shown.row_names[row]),
                                QString::fromStdString(shown.column_names[column]));
  // The scans the matrix covers, and how many of the cell's points each holds.
  const int on_screen = reviewScanOnScreen();
  std::vector<int> covered;
  if (confusionScope() == ConfusionScope::kScanOnScreen) {
    if (on_screen >= 0) covered.push_back(on_screen);
  } else {
    for (std::size_t i = 0; i < session_->scans().size(); ++i) covered.push_back(int(i));
  }
  std::vector<std::pair<int, int64_t>> holding;
  int64_t total = 0;
  for (int i : covered) {
    const int64_t n = session_->scans()[static_cast<std::size_t>(i)].confusion.at(row, column);
    if (n == 0) continue;
    holding.emplace_back(i, n);
    total += n;
  }
  if (holding.empty()) {
    confusion_result_->setText(tr("No points: %1.").arg(pair));
    return;
  }
  auto name = [this](int i) {
    const EvaluationPair& p = session_->scans()[static_cast<std::size_t>(i)].pair;
    return QString::fromStdString(p.sequence + "/" + p.frame);
  };
  QStringList where;
  for (std::size_t k = 0; k < holding.size() && k < 8; ++k) {
    where << tr("%1 (%L2)").arg(name(holding[k].first)).arg(holding[k].second);
  }
  if (holding.size() > 8) where << tr("%1 more").arg(holding.size() - 8);
  // The scan on screen when it holds some, else the first scan that does.
  int target = holding.front().first;
  for (const auto& [i, n] : holding) {
    if (i == on_screen) target = i;
  }
  int64_t on_target = 0;
  for (const auto& [i, n] : holding) {
    if (i == target) on_target = n;
  }
  confusion_result_->setText(tr("Selected %L1 points on %2. %3: %L4 points in %5 scan(s): %6.")
                                 .arg(on_target)
                                 .arg(name(target))
                                 .arg(pair)
                                 .arg(total)
                                 .arg(holding.size())
                                 .arg(where.join(", ")));
  if (target == on_screen) {
    selectCellOnScreen(target, row, column);
  } else {
    pending_cell_ = PendingCell{target, row, column};
    openScan(target);
  }
}

bool ReviewDock::selectCellOnScreen(int review_index, int row, int column) {
  auto points = session_->confusionCellPoints(static_cast<std::size_t>(review_index), row, column);
  if (!points) {
    confusion_result_->setText(QString::fromStdString(points.message()));
    return false;
  }
  const auto count = static_cast<qulonglong>(points->size());
  window_->selection()->selectPoints(std::move(points.value()));
  emit confusionCellSelected(review_index, row, column, count);
  return true;
}

bool ReviewDock::exportCsv(const QString& path) {
  if (!session_) return false;
  const Status written = writeReviewCsv(*session_, path.toStdString());
  if (!written) {
    QMessageBox::warning(this, tr("Export review"), QString::fromStdString(written.message()));
    return false;
  }
  return true;
}

bool ReviewDock::exportViewsPng(const QString& path) {
  // Written beside, then renamed, so a failed save leaves no half image.
  const QString temporary = path + ".part.png";
  if (!window_->screenshot().save(temporary, "PNG")) return false;
  QFile::remove(path);
  return QFile::rename(temporary, path);
}

}  // namespace lps

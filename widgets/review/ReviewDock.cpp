#include "widgets/review/ReviewDock.h"

#include <QCheckBox>
#include <QDir>
#include <QFileDialog>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>
#include <filesystem>

#include "model/review/ReviewCsv.h"
#include "model/viewing/ColourMode.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/review/BorderIoUChart.h"
#include "widgets/review/ConfusionHeatMap.h"
#include "widgets/review/ReviewMenu.h"
#include "widgets/studio/MainWindow.h"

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

ReviewDock::ReviewDock(MainWindow* window) : QDockWidget(tr("Review"), window), window_(window) {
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
  confusion_ = new ConfusionHeatMap(tabs_);
  border_ = new BorderIoUChart(tabs_);
  tabs_->addTab(scan_table_, tr("Scans"));
  tabs_->addTab(class_table_, tr("Classes"));
  tabs_->addTab(confusion_, tr("Confusion"));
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
  connect(error_map_, &QCheckBox::toggled, this, [this](bool) {
    if (window_->currentIndex() >= 0) onScanShown(window_->currentIndex());
  });
  connect(window_, &MainWindow::scanShown, this, &ReviewDock::onScanShown);
}

ReviewDock::~ReviewDock() {
  if (cancel_) *cancel_ = true;
  watcher_->waitForFinished();
}

ReviewDock* ReviewDock::install(MainWindow* window) {
  auto* dock = new ReviewDock(window);
  window->addDockWidget(Qt::RightDockWidgetArea, dock);
  dock->hide();
  QMenu* menu = reviewMenu(window);
  menu->addAction(tr("Open &review (GT + predictions)..."), dock, &ReviewDock::chooseAndOpen);
  QAction* map = menu->addAction(tr("&Error map over the baseline"));
  map->setCheckable(true);
  map->setChecked(true);
  connect(map, &QAction::toggled, dock, &ReviewDock::setErrorMapShown);
  connect(dock->error_map_, &QCheckBox::toggled, map, &QAction::setChecked);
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
  shown_map_scan_ = -1;
  fillTables();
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
  QStringList names, border_names;
  std::vector<double> border_pred, border_base;
  for (std::size_t c = 0; c < scores.classes.size(); ++c) {
    const ClassScores& cs = scores.classes[c];
    const int row = static_cast<int>(c);
    names << QString::fromStdString(cs.name);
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
  confusion_->setMatrix(names, scores.confusion);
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

void ReviewDock::onScanShown(int catalogue_index) {
  if (!session_ || !window_->catalogue() || catalogue_index < 0) return;
  const ScanEntry& entry = window_->catalogue()->entry(static_cast<std::size_t>(catalogue_index));
  const int index = session_->find(entry.sequence, entry.frame);
  if (index < 0 || !samePath(window_->catalogue()->path(), session_->options().dataset)) return;
  if (error_map_->isChecked()) {
    applyErrorMap(index);
  } else {
    // Give the window its own colours back.
    window_->setColourMode(window_->colourMode());
    shown_map_scan_ = -1;
  }
}

void ReviewDock::applyErrorMap(int review_index) {
  const ViewedScanPtr& viewed = window_->currentScan();
  if (!viewed) return;
  auto map = session_->errorMap(static_cast<std::size_t>(review_index));
  if (!map || map->points.size() != viewed->pointCount()) {
    summary_->setText(tr("Error map: %1")
                          .arg(map ? tr("point count differs from the scan")
                                   : QString::fromStdString(map.message())));
    return;
  }
  shown_map_ = std::move(map.value());
  shown_map_scan_ = review_index;
  const std::vector<Rgb> colours = errorMapColours(shown_map_);
  const RangeImage& image = viewed->image;
  window_->rangeView()->setImage(pixelColours(image, colours, {}), image.height(), image.width());
  window_->cloudView()->setPointColours(colours);
  window_->cloudView()->requestRender();
  emit errorMapApplied(review_index);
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

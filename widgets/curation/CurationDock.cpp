#include "widgets/curation/CurationDock.h"

#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>
#include <cmath>

#include "model/colouring/PointColouring.h"
#include "model/schema/LabelSchema.h"
#include "model/viewing/ColourMode.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/window/StudioHost.h"

namespace lps {
namespace {

// Sliders are integers: score and softmax in hundredths.
constexpr int kSteps = 100;
constexpr int kMaxPLimit = 500;

const char* decisionName(InstanceDecision d) {
  switch (d) {
    case InstanceDecision::kAuto:
      return "auto";
    case InstanceDecision::kAccept:
      return "accept";
    case InstanceDecision::kReject:
      return "reject";
  }
  return "";
}

QTableWidgetItem* cell(const QVariant& value) {
  auto* item = new QTableWidgetItem;
  item->setData(Qt::DisplayRole, value);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

QSlider* makeSlider(QWidget* parent, const QString& name, int max) {
  auto* slider = new QSlider(Qt::Horizontal, parent);
  slider->setObjectName(name);
  slider->setRange(0, max);
  return slider;
}

}  // namespace

CurationDock::CurationDock(StudioHost* window)
    : QDockWidget(tr("Pseudo-label curation"), window), window_(window) {
  setObjectName("CurationDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  summary_ = new QLabel(tr("Review -> Open pseudo-label set..."), body);
  summary_->setObjectName("CurationSummary");
  summary_->setWordWrap(true);
  layout->addWidget(summary_);

  auto* form = new QFormLayout;
  auto addSlider = [&](QSlider* slider, QLabel*& value, const QString& title) {
    value = new QLabel(body);
    value->setMinimumWidth(40);
    auto* row = new QHBoxLayout;
    row->addWidget(slider);
    row->addWidget(value);
    form->addRow(title, row);
    connect(slider, &QSlider::valueChanged, this, &CurationDock::onSlidersMoved);
  };
  score_ = makeSlider(body, "CurationScore", kSteps);
  p_limit_ = makeSlider(body, "CurationPLimit", kMaxPLimit);
  softmax_ = makeSlider(body, "CurationSoftmax", kSteps);
  addSlider(score_, score_value_, tr("Score"));
  addSlider(p_limit_, p_limit_value_, tr("P_limit"));
  addSlider(softmax_, softmax_value_, tr("Softmax"));
  layout->addLayout(form);

  scans_ = new QListWidget(body);
  scans_->setObjectName("CurationScans");
  scans_->setMaximumHeight(110);
  layout->addWidget(scans_);
  candidates_ = new QTableWidget(body);
  candidates_->setObjectName("CurationCandidates");
  candidates_->setSelectionBehavior(QAbstractItemView::SelectRows);
  candidates_->setSelectionMode(QAbstractItemView::SingleSelection);
  candidates_->verticalHeader()->setVisible(false);
  layout->addWidget(candidates_, 1);

  auto button = [&](const QString& text, const QString& name, auto slot) {
    auto* b = new QPushButton(text, body);
    b->setObjectName(name);
    connect(b, &QPushButton::clicked, this, slot);
    return b;
  };
  auto selectedRow = [this] { return candidates_->currentRow(); };
  auto* instance_row = new QHBoxLayout;
  instance_row->addWidget(new QLabel(tr("Instance:"), body));
  instance_row->addWidget(button(tr("Accept"), "CurationAcceptInstance", [=] {
    decideInstance(selectedRow(), InstanceDecision::kAccept);
  }));
  instance_row->addWidget(button(tr("Reject"), "CurationRejectInstance", [=] {
    decideInstance(selectedRow(), InstanceDecision::kReject);
  }));
  instance_row->addWidget(button(tr("Auto"), "CurationAutoInstance",
                                 [=] { decideInstance(selectedRow(), InstanceDecision::kAuto); }));
  layout->addLayout(instance_row);
  auto* scan_row = new QHBoxLayout;
  scan_row->addWidget(new QLabel(tr("Scan:"), body));
  scan_row->addWidget(
      button(tr("Accept"), "CurationAcceptScan", [this] { decideScan(ScanDecision::kAccepted); }));
  scan_row->addWidget(
      button(tr("Reject"), "CurationRejectScan", [this] { decideScan(ScanDecision::kRejected); }));
  scan_row->addWidget(button(tr("Accept all"), "CurationAcceptAll",
                             [this] { decideAllInstances(InstanceDecision::kAccept); }));
  scan_row->addWidget(button(tr("Reject all"), "CurationRejectAll",
                             [this] { decideAllInstances(InstanceDecision::kReject); }));
  layout->addLayout(scan_row);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(button(tr("Use window labels as hand edit"), "CurationTakeEdit",
                           [this] { takeWindowLabelsAsEdit(); }));
  bottom->addWidget(button(tr("Export..."), "CurationExport", [this] { chooseAndExport(); }));
  layout->addLayout(bottom);
  setWidget(body);

  watcher_ = new QFutureWatcher<Outcome>(this);
  connect(watcher_, &QFutureWatcher<Outcome>::finished, this, [this] {
    const Outcome outcome = watcher_->result();
    const bool ok = outcome && *outcome;
    const QString message =
        ok ? tr("exported %1 scans to %2")
                 .arg((*outcome)->scans_exported)
                 .arg(QString::fromStdString((*outcome)->manifest_path))
           : (outcome ? QString::fromStdString(outcome->message()) : tr("export failed"));
    summary_->setText(message);
    emit exportFinished(ok, message);
  });
  connect(scans_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row != current_) selectScan(row);
  });
  connect(window_, &StudioHost::scanShown, this, &CurationDock::onScanShown);
}

CurationDock::~CurationDock() { watcher_->waitForFinished(); }

CurationDock* CurationDock::install(StudioHost* window, QMenu* menu) {
  auto* dock = new CurationDock(window);
  window->addDockWidget(Qt::RightDockWidgetArea, dock);
  dock->hide();
  menu->addAction(tr("Open &pseudo-label set..."), dock, &CurationDock::chooseAndOpen);
  menu->addAction(tr("E&xport curated set..."), dock, &CurationDock::chooseAndExport);
  menu->addAction(dock->toggleViewAction());
  return dock;
}

void CurationDock::chooseAndOpen() {
  const QString root = QFileDialog::getExistingDirectory(
      this, tr("Pseudo-label set (written by lps pseudo generate)"));
  if (!root.isEmpty()) openSet(root);
}

void CurationDock::chooseAndExport() {
  if (!session_) return;
  const QString out = QFileDialog::getExistingDirectory(this, tr("Export the curated set into"));
  if (!out.isEmpty()) exportTo(out);
}

bool CurationDock::openSet(const QString& root) {
  auto set = PseudoLabelSet::open(root.toStdString());
  if (!set) {
    summary_->setText(tr("Cannot open: %1").arg(QString::fromStdString(set.message())));
    return false;
  }
  session_ = std::make_unique<CurationSession>(std::move(set.value()));
  current_ = -1;
  inputs_.reset();
  preview_.reset();
  show();
  scans_->blockSignals(true);
  scans_->clear();
  for (std::size_t i = 0; i < session_->scanCount(); ++i) {
    scans_->addItem(QString());
    refreshScanItem(static_cast<int>(i));
  }
  scans_->blockSignals(false);
  QString text = tr("%1 scans from %2").arg(session_->scanCount()).arg(root);
  if (!session_->set().keepsNetworkOutput()) {
    text += tr(" (no network labels or confidence kept: thresholds can only tighten)");
  }
  summary_->setText(text);
  setThresholds(session_->thresholds());
  if (!window_->openPath(root)) return false;
  if (session_->scanCount() > 0) selectScan(0);
  return true;
}

void CurationDock::refreshScanItem(int index) {
  if (!session_ || index < 0 || index >= scans_->count()) return;
  const PseudoLabelScan& scan = session_->set().scans()[static_cast<std::size_t>(index)];
  QString text =
      QString::fromStdString(scan.key()) +
      tr("  %1 candidates  [%2]")
          .arg(scan.candidates.size())
          .arg(scanDecisionName(session_->scanDecision(static_cast<std::size_t>(index))));
  if (session_->editedLabels(static_cast<std::size_t>(index))) text += tr("  edited");
  scans_->item(index)->setText(text);
}

void CurationDock::selectScan(int index) {
  if (!session_ || index < 0 || index >= static_cast<int>(session_->scanCount())) return;
  current_ = index;
  scans_->blockSignals(true);
  scans_->setCurrentRow(index);
  scans_->blockSignals(false);
  auto inputs = session_->set().loadInputs(static_cast<std::size_t>(index));
  if (!inputs) {
    summary_->setText(QString::fromStdString(inputs.message()));
    inputs_.reset();
    preview_.reset();
    return;
  }
  inputs_ = std::move(inputs.value());
  refreshPreview();
  const PseudoLabelScan& scan = session_->set().scans()[static_cast<std::size_t>(index)];
  if (const ScanCatalogue* catalogue = window_->catalogue()) {
    const std::size_t at = catalogue->find(scan.sequence, scan.frame);
    if (at < catalogue->size() && static_cast<int>(at) != window_->currentIndex()) {
      window_->showScan(static_cast<int>(at));
    }
  }
}

CurationThresholds CurationDock::sliderThresholds() const {
  return CurationThresholds()
      .minScore(score_->value() / double(kSteps))
      .pLimit(static_cast<std::size_t>(p_limit_->value()))
      .softmaxThreshold(softmax_->value() / double(kSteps));
}

void CurationDock::setThresholds(const CurationThresholds& t) {
  for (QSlider* s : {score_, p_limit_, softmax_}) s->blockSignals(true);
  score_->setValue(static_cast<int>(std::lround(t.min_score * kSteps)));
  p_limit_->setValue(static_cast<int>(std::min<std::size_t>(t.p_limit, kMaxPLimit)));
  softmax_->setValue(static_cast<int>(std::lround(t.softmax_threshold * kSteps)));
  for (QSlider* s : {score_, p_limit_, softmax_}) s->blockSignals(false);
  onSlidersMoved();
}

void CurationDock::onSlidersMoved() {
  const CurationThresholds t = sliderThresholds();
  score_value_->setText(QString::number(t.min_score, 'f', 2));
  p_limit_value_->setText(QString::number(t.p_limit));
  softmax_value_->setText(QString::number(t.softmax_threshold, 'f', 2));
  if (!session_) return;
  session_->setThresholds(t);
  refreshPreview();
}

void CurationDock::refreshPreview() {
  if (!session_ || current_ < 0 || !inputs_) return;
  preview_ = session_->preview(static_cast<std::size_t>(current_), *inputs_);
  fillCandidates();
  colourViews();
  emit previewUpdated();
}

void CurationDock::fillCandidates() {
  const int selected = candidates_->currentRow();
  const QStringList columns = {tr("id"),         tr("class"),    tr("score"),  tr("points"),
                               tr("mean conf."), tr("decision"), tr("outcome")};
  candidates_->clear();
  candidates_->setColumnCount(columns.size());
  candidates_->setHorizontalHeaderLabels(columns);
  const auto& instances = preview_->instances;
  candidates_->setRowCount(static_cast<int>(instances.size()));
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const CuratedInstance& ci = instances[k];
    const int row = static_cast<int>(k);
    candidates_->setItem(row, 0, cell(ci.candidate.instance_id));
    candidates_->setItem(row, 1, cell(QString::fromStdString(ci.candidate.class_name)));
    candidates_->setItem(row, 2, cell(ci.candidate.score));
    candidates_->setItem(row, 3, cell(static_cast<qlonglong>(ci.points)));
    candidates_->setItem(row, 4, cell(QString::number(ci.mean_confidence, 'f', 3)));
    candidates_->setItem(row, 5, cell(QString(decisionName(ci.decision))));
    candidates_->setItem(row, 6, cell(QString(instanceOutcomeName(ci.outcome))));
  }
  candidates_->resizeColumnsToContents();
  if (selected >= 0 && selected < candidates_->rowCount()) candidates_->selectRow(selected);
}

void CurationDock::colourViews() {
  const ViewedScanPtr& viewed = window_->currentScan();
  if (!preview_ || !viewed || !window_->catalogue() || current_ < 0) return;
  const PseudoLabelScan& scan = session_->set().scans()[static_cast<std::size_t>(current_)];
  if (viewed->entry.sequence != scan.sequence || viewed->entry.frame != scan.frame) return;
  if (viewed->pointCount() != preview_->labels.size()) return;
  const PanopticLabels* edited = session_->editedLabels(static_cast<std::size_t>(current_));
  const std::vector<Rgb> colours =
      semanticColours(edited ? *edited : preview_->labels, window_->schema());
  const RangeImage& image = viewed->image;
  window_->rangeView()->setImage(pixelColours(image, colours, {}), image.height(), image.width());
  window_->cloudView()->setPointColours(colours);
  window_->cloudView()->requestRender();
}

void CurationDock::onScanShown(int catalogue_index) {
  if (!session_ || !window_->catalogue() || catalogue_index < 0) return;
  const ScanEntry& entry = window_->catalogue()->entry(static_cast<std::size_t>(catalogue_index));
  for (std::size_t i = 0; i < session_->scanCount(); ++i) {
    const PseudoLabelScan& scan = session_->set().scans()[i];
    if (scan.sequence != entry.sequence || scan.frame != entry.frame) continue;
    if (static_cast<int>(i) != current_) {
      selectScan(static_cast<int>(i));
    } else {
      colourViews();
    }
    return;
  }
}

void CurationDock::decideInstance(int row, InstanceDecision decision) {
  if (!preview_ || row < 0 || row >= static_cast<int>(preview_->instances.size())) return;
  session_->setInstanceDecision(
      static_cast<std::size_t>(current_),
      preview_->instances[static_cast<std::size_t>(row)].candidate.instance_id, decision);
  refreshPreview();
}

void CurationDock::decideAllInstances(InstanceDecision decision) {
  if (!session_ || current_ < 0) return;
  session_->setAllInstances(static_cast<std::size_t>(current_), decision);
  refreshPreview();
}

void CurationDock::decideScan(ScanDecision decision) {
  if (!session_ || current_ < 0) return;
  session_->setScanDecision(static_cast<std::size_t>(current_), decision);
  refreshScanItem(current_);
}

bool CurationDock::takeWindowLabelsAsEdit() {
  const ViewedScanPtr& viewed = window_->currentScan();
  if (!session_ || current_ < 0 || !viewed) return false;
  const PseudoLabelScan& scan = session_->set().scans()[static_cast<std::size_t>(current_)];
  if (viewed->entry.sequence != scan.sequence || viewed->entry.frame != scan.frame) return false;
  // The annotation document holds the edits made with the editing tools; without one, the
  // labels the window loaded.
  const PanopticLabels* labels = viewed->hasLabels() ? &*viewed->labels : nullptr;
  const AnnotationController* editing = window_->editing();
  if (editing && editing->document() &&
      editing->document()->labels().size() == viewed->pointCount()) {
    labels = &editing->document()->labels();
  }
  if (!labels) return false;
  session_->setEditedLabels(static_cast<std::size_t>(current_), *labels);
  refreshScanItem(current_);
  colourViews();
  return true;
}

void CurationDock::exportTo(const QString& folder) {
  if (!session_ || isExporting()) return;
  summary_->setText(tr("Exporting to %1...").arg(folder));
  // The worker gets its own copy of the decisions, so curation can go on meanwhile.
  auto copy = std::make_shared<CurationSession>(*session_);
  const std::string out = folder.toStdString();
  watcher_->setFuture(QtConcurrent::run([copy, out]() -> Outcome {
    return std::make_shared<Result<CuratedSetReport>>(exportCuratedSet(*copy, out));
  }));
}

bool CurationDock::isExporting() const { return watcher_->isRunning(); }

}  // namespace lps

#include "widgets/prelabel/Prelabelling.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QToolButton>
#include <algorithm>

#include "model/io/ResourcePaths.h"
#include "model/prelabel/PredictionAcceptance.h"
#include "model/schema/LabelSchema.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/editing/EditingSession.h"
#include "widgets/editing/InstancePanelDock.h"
#include "widgets/prelabel/PredictionProgress.h"
#include "widgets/prelabel/PredictionRun.h"
#include "widgets/prelabel/PrelabelDock.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/window/ErrorReporter.h"
#include "widgets/window/StudioHost.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {

QString bundledModelPath() {
  return QString::fromStdString(resourcePath("models/efficientlps-lite.h5"));
}

Prelabelling* Prelabelling::install(StudioHost* window, QMenu* model_menu) {
  if (Prelabelling* existing = of(window)) return existing;
  return new Prelabelling(window, model_menu);
}

Prelabelling* Prelabelling::of(StudioHost* window) {
  return window->findChild<Prelabelling*>("Prelabelling", Qt::FindDirectChildrenOnly);
}

Prelabelling::Prelabelling(StudioHost* window, QMenu* model_menu)
    : QObject(window), window_(window) {
  setObjectName("Prelabelling");
  run_ = new PredictionRun(window->schema(), this);
  dock_ = new PrelabelDock(window);
  window->addDockWidget(Qt::RightDockWidgetArea, dock_);
  progress_ = new PredictionProgress(window->studioStatusBar());
  window->studioStatusBar()->addPermanentWidget(progress_);

  auto make = [this](const QString& text, const QKeySequence& key = QKeySequence()) {
    auto* action = new QAction(text, window_);
    if (!key.isEmpty()) action->setShortcut(key);
    window_->addAction(action);  // keys work whichever pane has the focus
    return action;
  };
  choose_model_ = make(tr("Choose &model..."));
  predict_scan_ = make(tr("Predict &current scan"), QKeySequence(tr("Ctrl+P")));
  predict_sequence_ = make(tr("Predict whole &sequence"), QKeySequence(tr("Ctrl+Shift+P")));
  cancel_ = make(tr("Cancel &prediction"));
  write_files_ = make(tr("&Write predictions beside the scans"));
  write_files_->setCheckable(true);
  show_prediction_ = make(tr("Show pre&diction"), QKeySequence(tr("P")));
  show_prediction_->setCheckable(true);
  low_confidence_ = make(tr("&Low confidence only"), QKeySequence(tr("L")));
  low_confidence_->setCheckable(true);
  accept_unlabelled_ = make(tr("Accept prediction for &unlabelled points"), QKeySequence(tr("A")));
  accept_all_ = make(tr("Accept prediction for &all points"), QKeySequence(tr("Shift+A")));
  accept_instances_ =
      make(tr("Accept prediction for selected &instances"), QKeySequence(tr("Alt+A")));
  next_uncertain_ = make(tr("&Next uncertain scan"), QKeySequence(tr("Ctrl+U")));

  model_menu->addSeparator();
  model_menu->addActions({choose_model_, predict_scan_, predict_sequence_, cancel_, write_files_});
  model_menu->addSeparator();
  model_menu->addActions({show_prediction_, low_confidence_, next_uncertain_});
  model_menu->addSeparator();
  model_menu->addActions({accept_unlabelled_, accept_all_, accept_instances_});
  model_menu->addSeparator();
  model_menu->addAction(dock_->toggleViewAction());

  connect(choose_model_, &QAction::triggered, this, [this] {
    const QString file = QFileDialog::getOpenFileName(window_, tr("Choose model"), QString(),
                                                      tr("EfficientLPS weights (*.h5)"));
    if (!file.isEmpty()) setModelPath(file);
  });
  connect(predict_scan_, &QAction::triggered, this, &Prelabelling::predictCurrentScan);
  connect(predict_sequence_, &QAction::triggered, this, &Prelabelling::predictSequence);
  connect(cancel_, &QAction::triggered, this, &Prelabelling::cancel);
  connect(write_files_, &QAction::toggled, run_, &PredictionRun::setWriteFiles);
  connect(show_prediction_, &QAction::toggled, this, &Prelabelling::setPredictionShown);
  connect(low_confidence_, &QAction::toggled, this, &Prelabelling::setLowConfidenceOnly);
  connect(accept_unlabelled_, &QAction::triggered, this, &Prelabelling::acceptUnlabelled);
  connect(accept_all_, &QAction::triggered, this, &Prelabelling::acceptAll);
  connect(accept_instances_, &QAction::triggered, this, &Prelabelling::acceptSelectedInstances);
  connect(next_uncertain_, &QAction::triggered, this, &Prelabelling::showNextUncertain);

  connect(dock_, &PrelabelDock::predictionShownToggled, this, &Prelabelling::setPredictionShown);
  connect(dock_, &PrelabelDock::lowConfidenceOnlyToggled, this,
          &Prelabelling::setLowConfidenceOnly);
  connect(dock_, &PrelabelDock::thresholdChanged, this, &Prelabelling::setThreshold);
  connect(dock_, &PrelabelDock::acceptUnlabelledRequested, this, &Prelabelling::acceptUnlabelled);
  connect(dock_, &PrelabelDock::acceptAllRequested, this, &Prelabelling::acceptAll);
  connect(dock_, &PrelabelDock::acceptInstancesRequested, this,
          &Prelabelling::acceptSelectedInstances);

  connect(progress_, &PredictionProgress::cancelRequested, this, &Prelabelling::cancel);
  connect(run_, &PredictionRun::progress, progress_, &PredictionProgress::setProgress);
  connect(run_, &PredictionRun::scanPredicted, this, &Prelabelling::onScanPredicted);
  connect(run_, &PredictionRun::finished, this, &Prelabelling::onRunFinished);
  connect(window_, &StudioHost::scanShown, this, &Prelabelling::onScanShown);

  dock_->setThreshold(threshold_);
  updateModelText();
  updateActions();
}

void Prelabelling::setModelPath(const QString& path) {
  chosen_model_ = path;
  updateModelText();
}

QString Prelabelling::modelPath() const {
  if (!chosen_model_.isEmpty()) return chosen_model_;
  const QString bundled = bundledModelPath();
  return QFileInfo::exists(bundled) ? bundled : QString();
}

void Prelabelling::updateModelText() {
  const QString path = modelPath();
  dock_->setModelText(path.isEmpty()
                          ? tr("No model: the bundled %1 is missing; use Model > Choose model...")
                                .arg(bundledModelPath())
                          : tr("Model: %1").arg(QFileInfo(path).fileName()));
}

bool Prelabelling::isRunning() const { return run_->isRunning(); }

void Prelabelling::cancel() {
  run_->cancel();
  progress_->cancelButton()->setEnabled(false);
}

bool Prelabelling::predictCurrentScan() {
  if (window_->currentIndex() < 0 || !window_->currentScan()) return false;
  return startRun({window_->currentIndex()}, tr("predicting the scan"));
}

bool Prelabelling::predictSequence() {
  const ScanCatalogue* catalogue = window_->catalogue();
  if (!catalogue || window_->currentIndex() < 0) return false;
  const std::string sequence =
      catalogue->entry(static_cast<std::size_t>(window_->currentIndex())).sequence;
  std::vector<int> indices;
  for (std::size_t i = 0; i < catalogue->size(); ++i) {
    if (catalogue->entry(i).sequence == sequence) indices.push_back(static_cast<int>(i));
  }
  return startRun(std::move(indices),
                  tr("predicting sequence %1").arg(QString::fromStdString(sequence)));
}

bool Prelabelling::startRun(std::vector<int> indices, const QString& what) {
  if (isRunning()) {
    window_->studioStatusBar()->setWarning(tr("a prediction is already running"));
    return false;
  }
  const QString model = modelPath();
  if (model.isEmpty()) {
    window_->errors()->report(bundledModelPath(),
                              tr("no model to predict with: the bundled model is not there "
                                 "(it is made by training); choose a .h5 with Model > Choose "
                                 "model..."));
    return false;
  }
  const ScanCatalogue* catalogue = window_->catalogue();
  std::vector<PredictionJob> jobs;
  for (int index : indices) {
    PredictionJob job;
    job.index = index;
    job.entry = catalogue->entry(static_cast<std::size_t>(index));
    // The scan on screen is in memory already; the others are read by the worker.
    if (index == window_->currentIndex() && window_->currentScan()) {
      job.scan = std::shared_ptr<const Scan>(window_->currentScan(), &window_->currentScan()->scan);
    }
    jobs.push_back(std::move(job));
  }
  const int total = static_cast<int>(jobs.size());
  if (!run_->start(model, std::move(jobs))) return false;
  progress_->begin(what, total);
  updateActions();
  return true;
}

void Prelabelling::onScanPredicted(int index, ScanPredictionPtr prediction) {
  if (index < 0 || !prediction) return;
  layer_.set(static_cast<std::size_t>(index), prediction);
  window_->markPredicted(index);  // the navigator marks every predicted scan, shown or not
  if (index == window_->currentIndex()) applyToCurrentScan();
  emit scanPredicted(index);
}

void Prelabelling::onRunFinished(bool cancelled, const QString& error) {
  progress_->end();
  if (!error.isEmpty()) window_->errors()->report(modelPath(), error);
  window_->studioStatusBar()->setWarning(
      cancelled         ? tr("prediction cancelled (%1 scan(s) predicted)").arg(layer_.size())
      : error.isEmpty() ? tr("%1 scan(s) predicted").arg(layer_.size())
                        : QString());
  updateActions();
  emit predictionFinished(cancelled, error);
}

void Prelabelling::onScanShown(int) {
  override_applied_ = false;  // the window drops the override when it shows another scan
  applyToCurrentScan();
}

ScanPredictionPtr Prelabelling::currentPrediction() const {
  if (window_->currentIndex() < 0 || !window_->currentScan()) return nullptr;
  ScanPredictionPtr p = layer_.find(static_cast<std::size_t>(window_->currentIndex()));
  return p && p->size() == window_->currentScan()->pointCount() && p->isComplete() ? p : nullptr;
}

void Prelabelling::applyToCurrentScan() {
  if (ScanPredictionPtr p = currentPrediction()) {
    const ViewedScanPtr& scan = window_->currentScan();
    if (!scan->hasPrediction() || scan->prediction->values() != p->labels.values() ||
        scan->confidence != p->confidence) {
      window_->attachPrediction(window_->currentIndex(), p->labels, p->confidence);
    }
  }
  applyDisplay();
  updateActions();
}

void Prelabelling::applyDisplay() {
  ScanPredictionPtr p = currentPrediction();
  std::shared_ptr<const PanopticLabels> labels;
  std::vector<uint8_t> mask;
  if (p && shown_) labels = std::shared_ptr<const PanopticLabels>(p, &p->labels);
  if (p && low_only_) mask = lowConfidenceMask(p->confidence, threshold_);
  // Only when it changes something: a redraw would paint over other docks' colourings (review).
  const bool wanted = labels || !mask.empty();
  if (wanted || override_applied_) {
    window_->setDisplayOverride(std::move(labels), std::move(mask));
    override_applied_ = wanted;
  }
  if (p) {
    const PredictionUncertainty u =
        layer_.uncertainty(static_cast<std::size_t>(window_->currentIndex()), threshold_);
    dock_->setLayerText(tr("Prediction: mean confidence %1, %2 point(s) (%3%) below %4")
                            .arg(u.mean_confidence, 0, 'f', 3)
                            .arg(u.low_confidence_points)
                            .arg(100.0 * u.low_confidence_share, 0, 'f', 1)
                            .arg(double(threshold_), 0, 'f', 2));
  } else {
    dock_->setLayerText(
        tr("no prediction for this scan (%1 scan(s) predicted)").arg(layer_.size()));
  }
}

void Prelabelling::setPredictionShown(bool on) {
  shown_ = on;
  if (show_prediction_->isChecked() != on) show_prediction_->setChecked(on);
  dock_->setPredictionShown(on);
  applyDisplay();
}

void Prelabelling::setLowConfidenceOnly(bool on) {
  low_only_ = on;
  if (low_confidence_->isChecked() != on) low_confidence_->setChecked(on);
  dock_->setLowConfidenceOnly(on);
  applyDisplay();
}

void Prelabelling::setThreshold(float threshold) {
  threshold_ = std::clamp(threshold, 0.f, 1.f);
  dock_->setThreshold(threshold_);
  applyDisplay();
}

void Prelabelling::updateActions() {
  const bool running = isRunning();
  const bool scan = window_->currentScan() != nullptr;
  predict_scan_->setEnabled(scan && !running);
  predict_sequence_->setEnabled(scan && window_->catalogue() && !running);
  cancel_->setEnabled(running);
  const bool acceptable = currentPrediction() && window_->editing()->hasDocument();
  for (QAction* a : {accept_unlabelled_, accept_all_, accept_instances_}) a->setEnabled(acceptable);
  dock_->setAcceptEnabled(acceptable);
  next_uncertain_->setEnabled(!layer_.empty());
}

bool Prelabelling::acceptPoints(std::vector<uint32_t> points, const QString& name) {
  ScanPredictionPtr p = currentPrediction();
  AnnotationDocument* doc = window_->editing()->document();
  if (!p || !doc || doc->size() != p->size()) {
    window_->studioStatusBar()->setWarning(tr("no prediction of this scan to accept"));
    return false;
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  points = keepEditable(std::move(points), window_->editing()->editable());
  std::vector<uint32_t> labels = acceptedLabels(doc->labels(), p->labels, points);
  enforceMinimumInstanceSize(doc->scan().points, doc->labels(), points, labels,
                             window_->session()->instancePanel()->minimumInstanceSize());
  const uint64_t before = doc->revision();
  if (!window_->editing()->check(
          doc->adoptLabels(points, labels, Provenance::kPredicted, name.toStdString()))) {
    return false;
  }
  if (doc->revision() == before) {
    window_->studioStatusBar()->setWarning(tr("the prediction changes nothing here"));
    return false;
  }
  return true;
}

bool Prelabelling::acceptUnlabelled() {
  const AnnotationDocument* doc = window_->editing()->document();
  if (!doc) return false;
  return acceptPoints(unlabelledPoints(doc->labels()), tr("Accept prediction (unlabelled)"));
}

bool Prelabelling::acceptAll() {
  const AnnotationDocument* doc = window_->editing()->document();
  if (!doc) return false;
  return acceptPoints(allPoints(doc->size()), tr("Accept prediction (all points)"));
}

bool Prelabelling::acceptSelectedInstances() {
  const AnnotationDocument* doc = window_->editing()->document();
  ScanPredictionPtr p = currentPrediction();
  if (!doc || !p) return false;
  const std::vector<InstanceRef> instances =
      window_->session()->instancePanel()->selectedInstances();
  if (!instances.empty()) {
    return acceptPoints(membersOfInstances(doc->labels(), instances),
                        tr("Accept prediction (instances)"));
  }
  std::vector<uint32_t> selected;
  for (int32_t point : window_->selection()->selectedPoints()) {
    if (point >= 0) selected.push_back(static_cast<uint32_t>(point));
  }
  const std::vector<uint32_t> members = predictedInstancesAt(p->labels, selected);
  if (members.empty()) {
    window_->studioStatusBar()->setWarning(
        tr("select instances in the Instances panel, or points of a predicted instance"));
    return false;
  }
  return acceptPoints(members, tr("Accept prediction (instances)"));
}

bool Prelabelling::showNextUncertain() {
  std::optional<std::size_t> current;
  if (window_->currentIndex() >= 0) current = static_cast<std::size_t>(window_->currentIndex());
  const std::optional<std::size_t> next = layer_.nextUncertain(current, threshold_);
  if (!next) {
    window_->studioStatusBar()->setWarning(tr("no predicted scans yet"));
    return false;
  }
  if (current && *next == *current) return true;
  window_->showScan(static_cast<int>(*next));
  return true;
}

}  // namespace lps

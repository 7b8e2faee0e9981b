#include "widgets/studio/MainWindow.h"

#include <QCloseEvent>
#include <QDir>
#include <QFileInfo>
#include <QPainter>
#include <QSettings>
#include <QSplitter>

#include "model/annotation/EditJournal.h"
#include "model/annotation/PendingJournals.h"
#include "model/io/LabelFile.h"
#include "model/viewing/ClassVisibility.h"
#include "model/viewing/EditFilters.h"
#include "model/viewing/HiddenReason.h"
#include "model/viewing/InstanceBoxes.h"
#include "widgets/actions/ActionTable.h"
#include "widgets/classes/ClassPanelDock.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/EditFilterDock.h"
#include "widgets/editing/EditingSession.h"
#include "widgets/editing/InstancePanelDock.h"
#include "widgets/loading/ScanLoader.h"
#include "widgets/navigator/ScanNavigatorDock.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/studio/LegendContent.h"
#include "widgets/studio/RangeImagePanel.h"
#include "widgets/window/ErrorReporter.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {

MainWindow::MainWindow(LabelSchema schema, StudioOptions options,
                       const FeatureInstaller& install_features, QWidget* parent)
    : StudioHost(parent), schema_(std::move(schema)), options_(options) {
  setWindowTitle(tr("LPS Studio[*]"));
  setObjectName("LpsStudioMainWindow");
  errors_ = new ErrorReporter(this);
  errors_->setDialogsEnabled(options_.error_dialogs);
  selection_ = new ViewSelectionModel(this);
  loader_ = new ScanLoader(options_.cache_capacity, this);

  splitter_ = new QSplitter(Qt::Vertical, this);
  splitter_->setObjectName("ViewSplitter");
  range_panel_ = new RangeImagePanel(splitter_);
  cloud_view_ = new PointCloudView(splitter_);
  splitter_->addWidget(range_panel_);
  splitter_->addWidget(cloud_view_);
  splitter_->setStretchFactor(0, 1);
  splitter_->setStretchFactor(1, 3);
  setCentralWidget(splitter_);

  navigator_ = new ScanNavigatorDock(this);
  class_panel_ = new ClassPanelDock(this);
  class_panel_->setSchema(schema_);
  addDockWidget(Qt::LeftDockWidgetArea, navigator_);
  addDockWidget(Qt::RightDockWidgetArea, class_panel_);
  status_ = new StudioStatusBar(this);
  setStatusBar(status_);

  session_ = EditingSession::install(this);  // palette, instances, filters, tools, saving
  connect(session_->controller(), &AnnotationController::labelsChanged, this,
          &MainWindow::onLabelsChanged);
  connect(session_->editFilters(), &EditFilterDock::filtersChanged, this, &MainWindow::recolour);
  createActions(install_features);
  session_->updateHistoryActions();

  connect(loader_, &ScanLoader::scanReady, this, &MainWindow::onScanReady);
  connect(loader_, &ScanLoader::loadFailed, this, &MainWindow::onLoadFailed);
  connect(loader_, &ScanLoader::loadingStarted, this, [this](int index) {
    if (catalogue_) {
      status_->setLoading(tr("loading %1").arg(catalogue_->displayName(index).c_str()));
    }
  });
  connect(navigator_, &ScanNavigatorDock::scanRequested, this, &MainWindow::showScan);
  connect(class_panel_, &ClassPanelDock::visibilityChanged, this, &MainWindow::recolour);

  // Linking: the views report, the selection model decides, both views draw the result.
  RangeImageView* range = range_panel_->view();
  connect(range, &RangeImageView::pixelHovered, selection_, &ViewSelectionModel::hoverPixel);
  connect(range, &RangeImageView::pixelClicked, selection_, &ViewSelectionModel::selectPixel);
  connect(cloud_view_, &PointCloudView::pointPicked, this, [this](int point) {
    selection_->selectPoints(point >= 0 ? std::vector<int32_t>{point} : std::vector<int32_t>{});
  });
  connect(selection_, &ViewSelectionModel::hoverChanged, this, [this] {
    range_panel_->view()->setHoverMarker(selection_->hoveredPixel());
    cloud_view_->setHighlightedPoints(selection_->hoveredPoints());
    cloud_view_->requestRender();
    updateCursorInfo();
  });
  connect(selection_, &ViewSelectionModel::selectionChanged, this,
          &MainWindow::updateSelectionMarks);

  resize(1600, 1000);
  // The range image needs its 64 stretched rows and the legend; the 3D view takes the rest.
  splitter_->setSizes({64 * rangeView()->rowStretch() + 40, 700});
  if (options_.use_settings) restoreSettings();
  updateModeActions();
}

MainWindow::~MainWindow() = default;

AnnotationController* MainWindow::editing() const { return session_->controller(); }

QAction* MainWindow::undoAction() const { return actions_->action("UndoAction"); }
QAction* MainWindow::redoAction() const { return actions_->action("RedoAction"); }
QAction* MainWindow::clearSelectionAction() const {
  return actions_->action("ClearSelectionAction");
}

RangeImageView* MainWindow::rangeView() const { return range_panel_->view(); }

bool MainWindow::openPath(const QString& path, int first_scan) {
  Result<ScanCatalogue> opened = ScanCatalogue::open(path.toStdString());
  if (!opened) {
    errors_->report(path, QString::fromStdString(opened.message()));
    return false;
  }
  catalogue_ = std::move(opened.value());
  current_.reset();
  current_index_ = -1;
  journal_scans_ = lps::scansWithJournals(catalogue_->entries());
  loader_->setEntries(catalogue_->entries());
  navigator_->setCatalogue(*catalogue_);
  recent_.add(QFileInfo(path).absoluteFilePath());
  rebuildRecentMenu();
  setWindowTitle(tr("LPS Studio - %1[*]").arg(QFileInfo(path).fileName()));
  if (options_.use_settings) QSettings().setValue("lastPath", QFileInfo(path).absoluteFilePath());
  showScan(first_scan >= 0 && first_scan < static_cast<int>(catalogue_->size()) ? first_scan : 0);
  return true;
}

bool MainWindow::reopenLastScan() {
  QSettings settings;
  const QString path = settings.value("lastPath").toString();
  if (path.isEmpty() || !QFileInfo::exists(path)) return false;
  return openPath(path, settings.value("lastScan", 0).toInt());
}

QString MainWindow::datasetFolder() const {
  if (!catalogue_) return QString();
  const QFileInfo info(QString::fromStdString(catalogue_->path()));
  return info.isDir() ? info.absoluteFilePath() : info.absolutePath();
}

QString MainWindow::folderBesideDataset() const {
  const QString dataset = datasetFolder();
  if (dataset.isEmpty()) return QString();
  QDir beside(dataset);
  return beside.cdUp() ? beside.absolutePath() : dataset;
}

QString MainWindow::sequenceFolder() const {
  if (!current_) return datasetFolder();
  // labels/NNNNNN.label lies in the sequence folder's labels/.
  QDir labels = QFileInfo(QString::fromStdString(current_->entry.label_path)).absoluteDir();
  return labels.cdUp() ? labels.absolutePath() : datasetFolder();
}

QStringList MainWindow::scansWithJournals() const {
  QStringList names;
  if (!catalogue_) return names;
  for (std::size_t k : journal_scans_) {
    if (static_cast<int>(k) == current_index_) continue;  // its own question covers it
    // A journal recovered or discarded since is gone.
    if (!QFileInfo::exists(QString::fromStdString(journalPathFor(catalogue_->entry(k).label_path))))
      continue;
    names << QString::fromStdString(catalogue_->displayName(k));
  }
  return names;
}

void MainWindow::showScan(int index) {
  if (!catalogue_ || index < 0 || index >= static_cast<int>(catalogue_->size())) return;
  if (index != current_index_ && !session_->resolveUnsavedChanges()) {
    if (current_index_ >= 0) navigator_->setCurrent(static_cast<std::size_t>(current_index_));
    return;
  }
  // No row (or selection) of this scan's instances outlives the switch: Merge or Delete must
  // never act on the next scan's instances of the same ids. The rows come back with the scan.
  if (index != current_index_) session_->instancePanel()->clear();
  loader_->request(index);
}

void MainWindow::showNext() {
  const int target = loader_->wanted() >= 0 ? loader_->wanted() : current_index_;
  showScan(target + 1);
}

void MainWindow::showPrevious() {
  const int target = loader_->wanted() >= 0 ? loader_->wanted() : current_index_;
  showScan(target - 1);
}

void MainWindow::onScanReady(int index, ViewedScanPtr scan) {
  status_->setLoading(QString());
  display_labels_.reset();
  display_mask_.clear();
  current_ = std::move(scan);
  current_index_ = index;
  selection_->setScan(current_);  // before openDocument may give the scan its empty labels
  if (options_.use_settings) QSettings().setValue("lastScan", index);
  QStringList warnings;
  for (const std::string& warning : current_->warnings) warnings << QString::fromStdString(warning);
  const QStringList journals = scansWithJournals();
  if (!journals.isEmpty()) {
    warnings << tr("unsaved edits (autosave journal) on %1: open to recover")
                    .arg(journals.mid(0, 5).join(", ") +
                         (journals.size() > 5 ? tr(" and %1 more").arg(journals.size() - 5) : ""));
  }
  status_->setWarning(warnings.join("; "));
  const PanopticLabels* labels = current_->displayedLabels();
  // No counts while a recovery question may be open: they show the scan once its labels are
  // settled (refreshEditingPanels), with the recovered edits.
  class_panel_->setCounts(std::map<uint32_t, std::size_t>());
  cloud_view_->setScan(current_);
  cloud_view_->setInstanceBoxes(
      labels ? instanceBoxes(current_->scan, *labels, schema_) : std::vector<InstanceBox>(),
      schema_);
  if (!colourModeAvailable(mode_, *current_)) mode_ = preferredColourMode(*current_);
  emit scanOpening(index);
  session_->openDocument();
  if (!editing()->document()) {
    const PanopticLabels* shown = current_->displayedLabels();  // openDocument may replace it
    if (shown) class_panel_->setCounts(countPointsPerClass(*shown));
  }
  if (!colourModeAvailable(mode_, *current_)) mode_ = preferredColourMode(*current_);
  updateModeActions();
  recolour();
  navigator_->setCurrent(static_cast<std::size_t>(index));
  status_->setScan(QString::fromStdString(catalogue_->displayName(index)),
                   static_cast<qulonglong>(current_->pointCount()));
  // Neighbours load while the user looks at this scan.
  loader_->prefetch(index + 1);
  loader_->prefetch(index - 1);
  emit scanShown(index);
}

void MainWindow::onLoadFailed(int index, const QString& file, const QString& message) {
  status_->setLoading(QString());
  session_->refreshEditingPanels();  // the scan on screen stays: so do its instances
  if (index >= 0 && index < static_cast<int>(catalogue_ ? catalogue_->size() : 0)) {
    navigator_->setCurrent(static_cast<std::size_t>(index));
  }
  errors_->report(file, message);
}

bool MainWindow::attachPrediction(const QString& label_path) {
  if (!current_) return false;
  Result<PanopticLabels> read = readLabelFile(label_path.toStdString(), current_->pointCount());
  if (!read) {
    errors_->report(label_path, QString::fromStdString(read.message()));
    return false;
  }
  return attachPrediction(current_index_, std::move(read.value()), current_->confidence);
}

bool MainWindow::attachPrediction(int index, PanopticLabels labels, std::vector<float> confidence) {
  if (!current_ || index != current_index_ || labels.size() != current_->pointCount() ||
      (!confidence.empty() && confidence.size() != current_->pointCount())) {
    return false;
  }
  auto with_prediction = std::make_shared<ViewedScan>(*current_);
  with_prediction->prediction = std::move(labels);
  with_prediction->confidence = std::move(confidence);
  replaceCurrentScan(with_prediction);
  markPredicted(current_index_);
  recolour();
  return true;
}

bool MainWindow::attachReviewErrors(int index, std::shared_ptr<const PointErrorMap> map) {
  if (!current_ || index != current_index_) return false;
  if (map && map->points.size() != current_->pointCount()) return false;
  if (map == current_->review_errors) return true;
  auto reviewed = std::make_shared<ViewedScan>(*current_);
  reviewed->review_errors = std::move(map);
  current_ = reviewed;
  // Not into the loader's cache: the dock attaches the open review's map whenever a scan shows.
  // Same points, so the selection stays.
  std::vector<int32_t> selected = selection_->selectedPoints();
  selection_->setScan(current_);
  if (!selected.empty()) selection_->selectPoints(std::move(selected));
  // Only the Review mode's colours depend on the map.
  const bool was_review = mode_ == ColourMode::kReview;
  if (!colourModeAvailable(mode_, *current_)) mode_ = preferredColourMode(*current_);
  updateModeActions();
  if (was_review) recolour();
  return true;
}

void MainWindow::markPredicted(int index) {
  changeScanState(index, [](ScanState& state) { state.predicted = true; });
}

void MainWindow::replaceCurrentScan(ViewedScanPtr scan) {
  current_ = std::move(scan);
  if (current_index_ >= 0) loader_->replace(current_index_, current_);
  selection_->updateScan(current_);
  updateModeActions();
}

void MainWindow::changeScanState(int index, const std::function<void(ScanState&)>& change) {
  if (!catalogue_ || index < 0 || index >= static_cast<int>(catalogue_->size())) return;
  const auto i = static_cast<std::size_t>(index);
  ScanState state = catalogue_->state(i);
  change(state);
  // An aggregation stroke reports every scan it touched: the list is redrawn only on a change.
  if (state == catalogue_->state(i)) return;
  catalogue_->setState(i, state);
  navigator_->setState(i, state);
}

QString MainWindow::describePoint(int32_t i) const {
  if (i < 0 || static_cast<std::size_t>(i) >= current_->pointCount()) return QString();
  const LidarPoint& p = current_->scan.points[i];
  auto class_name = [this](uint32_t raw) {
    return tr("%1 (%2)").arg(QString::fromStdString(schema_.rawName(raw))).arg(raw);
  };
  QString label = tr("no labels");
  // While editing, the document's labels are the ones on screen (as in recolour).
  const AnnotationDocument* doc = editing()->document();
  if (const PanopticLabels* labels = doc ? &doc->labels() : current_->displayedLabels()) {
    label = tr("%1, instance %2").arg(class_name(labels->semantic(i))).arg(labels->instance(i));
  }
  QString text = tr("point %1, %2, range %3 m, intensity %4")
                     .arg(i)
                     .arg(label)
                     .arg(double(p.range()), 0, 'f', 2)
                     .arg(double(p.intensity), 0, 'f', 2);
  // The modes that show the model's output name what the model said about the point.
  if ((mode_ == ColourMode::kConfidence || mode_ == ColourMode::kError) &&
      current_->hasPrediction()) {
    text += tr(", predicted %1").arg(class_name(current_->prediction->semantic(i)));
    if (current_->hasConfidence()) {
      text += tr(", confidence %1").arg(double(current_->confidence[i]), 0, 'f', 3);
    }
  }
  const QString hidden = hiddenText(i);
  return hidden.isEmpty() ? text : tr("%1; %2").arg(text, hidden);
}

QString MainWindow::hiddenText(int32_t i) const {
  const auto point = static_cast<std::size_t>(i);
  if (point >= editable_.size() || editable_[point]) return QString();
  const AnnotationDocument* doc = editing()->document();
  const PanopticLabels* labels = doc ? &doc->labels() : current_->displayedLabels();
  const bool have = labels && labels->size() == current_->pointCount();
  switch (hiddenReason(current_->scan.points[point], have ? labels->raw(point) : 0u, have,
                       class_panel_->visibility(), session_->editFilters()->filters())) {
    case HiddenReason::kClassSwitchedOff:
      return tr("hidden: class switched off in the class panel");
    case HiddenReason::kGroundHidden:
      return tr("hidden: ground hidden in the class panel");
    case HiddenReason::kEditFilters:
      return tr("hidden by the edit filters");
    case HiddenReason::kShown:
      break;
  }
  // Neither: pre-labelling's low-confidence filter (setDisplayOverride's mask) hides it.
  return tr("hidden by the low-confidence filter (pre-labelling)");
}

void MainWindow::updateCursorInfo() {
  const int pixel = selection_->hoveredPixel();
  if (!current_ || pixel < 0) {
    status_->setCursorInfo(selectionText());  // nothing hovered: the selection, if any
    return;
  }
  const RangeImage& image = current_->image;
  const int row = pixel / image.width(), col = pixel % image.width();
  const std::vector<int32_t>& points = selection_->hoveredPoints();
  if (points.empty()) {
    status_->setCursorInfo(tr("pixel (%1, %2): empty").arg(row).arg(col));
    return;
  }
  QString text = tr("pixel (%1, %2): %3").arg(row).arg(col).arg(describePoint(points.front()));
  if (points.size() > 1) text += tr(", %1 hidden behind").arg(points.size() - 1);
  status_->setCursorInfo(text);
}

void MainWindow::updateSelectionMarks() {
  range_panel_->view()->setSelectedPixels(selection_->selectedPixels());
  // A point picked in the 3D view (or by the problems list) scrolls the range image to it.
  if (!selection_->selectedPixels().empty()) {
    range_panel_->view()->ensurePixelVisible(selection_->selectedPixels().front());
  }
  cloud_view_->setSelectedPoints(selection_->selectedPoints());
  cloud_view_->requestRender();
  const QString text = selectionText();
  if (!text.isEmpty()) status_->setCursorInfo(text);
}

QString MainWindow::selectionText() const {
  const auto& points = selection_->selectedPoints();
  if (points.empty() || !current_) return QString();
  if (points.size() == 1) return tr("selected %1").arg(describePoint(points.front()));
  return tr("selected %1 points at %2 pixel(s), first %3")
      .arg(points.size())
      .arg(selection_->selectedPixels().size())
      .arg(describePoint(points.front()));
}

void MainWindow::showPane(Pane pane) {
  range_panel_->setVisible(pane != Pane::kPointCloud);
  cloud_view_->setVisible(pane != Pane::kRangeImage);
}

QImage MainWindow::screenshot() {
  cloud_view_->renderNow();
  QImage image = grab().toImage();
  // Compose the GL view from its own framebuffer: a widget grab does not always include it.
  if (cloud_view_->isVisible()) {
    const QImage gl = cloud_view_->grabFramebuffer();
    QPainter painter(&image);
    const QPoint origin = cloud_view_->mapTo(this, QPoint(0, 0));
    painter.drawImage(QRect(origin, cloud_view_->size()), gl);
  }
  return image;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!session_->resolveUnsavedChanges()) {
    event->ignore();
    return;
  }
  editing()->close(false);
  if (options_.use_settings) saveSettings();
  cloud_view_->setOrbiting(false);
  event->accept();
}

void MainWindow::restoreSettings() {
  QSettings settings;
  recent_.load(settings);
  rebuildRecentMenu();
  restoreGeometry(settings.value("geometry").toByteArray());
  restoreState(settings.value("windowState").toByteArray());
  splitter_->restoreState(settings.value("splitter").toByteArray());
  range_panel_->view()->setRowStretch(settings.value("rowStretch", 4).toInt());
  cloud_view_->setPointSize(settings.value("pointSize", 2.0).toDouble());
  const QColor background = settings.value("background").value<QColor>();
  if (background.isValid()) cloud_view_->setBackgroundColour(background);
  actions_->action("PaletteAllClassesAction")
      ->setChecked(settings.value("paletteAllClasses", false).toBool());
  actions_->action("FitRangeWidthAction")
      ->setChecked(settings.value("rangeFitWidth", false).toBool());
}

void MainWindow::saveSettings() {
  QSettings settings;
  recent_.save(settings);
  settings.setValue("geometry", saveGeometry());
  settings.setValue("windowState", saveState());
  settings.setValue("splitter", splitter_->saveState());
  settings.setValue("rowStretch", range_panel_->view()->rowStretch());
  settings.setValue("pointSize", cloud_view_->pointSize());
  settings.setValue("background", cloud_view_->backgroundColour());
  settings.setValue("paletteAllClasses", actions_->action("PaletteAllClassesAction")->isChecked());
  settings.setValue("rangeFitWidth", actions_->action("FitRangeWidthAction")->isChecked());
}

}  // namespace lps

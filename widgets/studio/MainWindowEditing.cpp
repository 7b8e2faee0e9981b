// The editing half of the main window: tools in both views, palette and instance panel,
// filters, undo/redo, saving with the unsaved-changes prompt, autosave recovery and export.

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>

#include "model/annotation/RangeImageSelection.h"
#include "model/annotation/ScanExport.h"
#include "model/annotation/SplitPlane.h"
#include "model/io/LabelFile.h"
#include "model/viewing/ClassVisibility.h"
#include "model/viewing/ColourPatch.h"
#include "model/viewing/DrawnShape.h"
#include "model/viewing/InstanceBoxes.h"
#include "widgets/actions/ActionTable.h"
#include "widgets/classes/ClassPanelDock.h"
#include "widgets/cloudview/CameraFraming.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/EditFilterDock.h"
#include "widgets/editing/InstancePanelDock.h"
#include "widgets/editing/PaletteKeys.h"
#include "widgets/loading/ScanLoader.h"
#include "widgets/navigator/ScanNavigatorDock.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/studio/ErrorReporter.h"
#include "widgets/studio/MainWindow.h"
#include "widgets/studio/StudioStatusBar.h"

namespace lps {

namespace fs = std::filesystem;

namespace {

constexpr float kCloudBrushScale = 4.f;  // 3D brush radius in screen pixels per range pixel
constexpr int kPanelRefreshMs = 150;     // instance list and counts follow a stroke, not a sample

}  // namespace

void MainWindow::createEditing() {
  editing_ = new AnnotationController(schema_, options_.editing, this);
  editing_->setRegistry(registry_.get());
  registry_->addListener([this](const std::string& label_path, const DocumentChange& change) {
    onSharedDocumentChanged(label_path, change);
  });
  using Choice = AnnotationController::RecoveryChoice;
  editing_->setRecoveryQuestion([this](const QString& label_path) {
    const QString& answer = options_.recovery_answer;
    if (!answer.isEmpty()) return answer == "recover" ? Choice::kRecover : Choice::kDiscard;
    // Without dialogs (tests, screenshots) nobody can answer: the journal waits for a session.
    if (!options_.error_dialogs) return Choice::kKeep;
    const auto button = QMessageBox::question(
        this, tr("Recover edits"),
        tr("%1 has unsaved edits from an earlier session (autosave journal). Recover them?")
            .arg(label_path),
        QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel, QMessageBox::Yes);
    return button == QMessageBox::Yes  ? Choice::kRecover
           : button == QMessageBox::No ? Choice::kDiscard
                                       : Choice::kKeep;
  });
  palette_ = new ClassPaletteDock(this);
  palette_->setSchema(schema_);
  instance_panel_ = new InstancePanelDock(this);
  instance_panel_->setSchema(schema_);
  edit_filters_ = new EditFilterDock(this);
  // Instances and filters share the class panel's place as tabs: the window must still fit
  // a small screen (and the 900 x 600 screenshots).
  addDockWidget(Qt::LeftDockWidgetArea, palette_);
  tabifyDockWidget(class_panel_, instance_panel_);
  tabifyDockWidget(class_panel_, edit_filters_);
  class_panel_->raise();
  editing_->setCurrentClass(palette_->currentClass());
  connect(palette_, &ClassPaletteDock::currentClassChanged, editing_,
          &AnnotationController::setCurrentClass);

  connect(editing_, &AnnotationController::labelsChanged, this, &MainWindow::onLabelsChanged);
  connect(editing_, &AnnotationController::historyChanged, this, &MainWindow::updateHistoryActions);
  connect(editing_, &AnnotationController::editRejected, this,
          [this](const QString& message) { status_->setWarning(message); });
  connect(editing_, &AnnotationController::saveFailed, this,
          [this](const QString& file, const QString& message) {
            errors_->report(file, tr("not saved, the edits are kept: %1").arg(message));
          });
  connect(editing_, &AnnotationController::autosaveProblem, this,
          [this](const QString& message) { status_->setWarning(tr("autosave: %1").arg(message)); });
  connect(editing_, &AnnotationController::recovered, this, [this](int records, int points) {
    status_->setWarning(tr("recovered %1 edit(s) on %2 point(s) from the autosave journal")
                            .arg(records)
                            .arg(points));
  });
  connect(edit_filters_, &EditFilterDock::filtersChanged, this, &MainWindow::recolour);

  panel_refresh_ = new QTimer(this);
  panel_refresh_->setSingleShot(true);
  panel_refresh_->setInterval(kPanelRefreshMs);
  connect(panel_refresh_, &QTimer::timeout, this, &MainWindow::refreshEditingPanels);

  connect(instance_panel_, &InstancePanelDock::instanceActivated, this,
          [this](InstanceRef instance) { editing_->setActiveInstance(instance); });
  connect(instance_panel_, &InstancePanelDock::frameRequested, this, &MainWindow::frameInstance);
  connect(instance_panel_, &InstancePanelDock::mergeRequested, this,
          [this](std::vector<InstanceRef> instances) {
            if (auto* doc = editing_->document())
              runInstanceOperation(doc->mergeInstances(instances));
          });
  connect(instance_panel_, &InstancePanelDock::splitRequested, this,
          [this](InstanceRef instance, float distance) {
            auto* doc = editing_->document();
            if (!doc) return;
            auto parts = doc->splitInstanceByConnectivity(instance, distance,
                                                          instance_panel_->minimumInstanceSize());
            runInstanceOperation(parts ? Status::ok() : Status(parts.error()));
          });
  connect(instance_panel_, &InstancePanelDock::planeSplitRequested, this, [this](InstanceRef ref) {
    auto* doc = editing_->document();
    if (!doc) return;
    const auto plane = crossSplitPlane(doc->scan(), instanceMembers(doc->labels(), ref));
    if (!plane) return;
    auto part = doc->splitInstanceByPlane(ref, *plane);
    runInstanceOperation(part ? Status::ok() : Status(part.error()));
  });
  connect(instance_panel_, &InstancePanelDock::deleteRequested, this, [this](InstanceRef ref) {
    if (auto* doc = editing_->document()) runInstanceOperation(doc->deleteInstance(ref, 0));
  });

  export_watcher_ = new QFutureWatcher<Status>(this);
  exported_count_ = std::make_shared<std::atomic<std::size_t>>(0);
  connect(export_watcher_, &QFutureWatcher<Status>::finished, this, [this] {
    const Status status = export_watcher_->result();
    if (!status) errors_->report(tr("export"), QString::fromStdString(status.message()));
    status_->setLoading(QString());
    const std::size_t count = exported_count_->load();
    const QString message = !status ? QString::fromStdString(status.message())
                            : count == 1
                                ? tr("exported 1 scan to %1").arg(export_folder_)
                                : tr("exported %1 scans to %2").arg(count).arg(export_folder_);
    if (status) status_->setWarning(message);
    emit exportFinished(status.isOk(), message);
  });
  connectRangeTools();
  connectCloudTools();
}

void MainWindow::runInstanceOperation(const Status& status) {
  editing_->check(status);
  refreshEditingPanels();
}

void MainWindow::setEditTool(EditTool tool) {
  edit_tool_ = tool;
  if (tool_actions_.count(tool)) tool_actions_[tool]->setChecked(true);
  const RangeTool range = tool == EditTool::kBrush     ? RangeTool::kBrush
                          : tool == EditTool::kPolygon ? RangeTool::kLasso
                          : tool == EditTool::kFill    ? RangeTool::kFill
                                                       : RangeTool::kNone;
  const CloudTool cloud = tool == EditTool::kBrush     ? CloudTool::kBrush
                          : tool == EditTool::kPolygon ? CloudTool::kLasso
                          : tool == EditTool::kBox     ? CloudTool::kBox
                                                       : CloudTool::kNone;
  rangeView()->setTool(range);
  cloud_view_->setTool(cloud);
  updateToolInfo();
  emit editToolChanged(tool);
}

void MainWindow::updateToolInfo() {
  if (!status_) return;
  const QString name = edit_tool_ == EditTool::kBrush     ? tr("brush")
                       : edit_tool_ == EditTool::kPolygon ? tr("polygon")
                       : edit_tool_ == EditTool::kBox     ? tr("box")
                       : edit_tool_ == EditTool::kFill    ? tr("fill")
                                                          : tr("navigate");
  status_->setToolInfo(edit_tool_ == EditTool::kBrush
                           ? tr("tool: %1, radius %2 px").arg(name).arg(double(brush_radius_))
                           : tr("tool: %1").arg(name));
}

void MainWindow::setBrushRadius(float pixels) {
  brush_radius_ = std::clamp(pixels, 0.f, 50.f);
  rangeView()->setBrushRadius(brush_radius_);
  cloud_view_->setBrushOutlineRadius(kCloudBrushScale * brush_radius_);
  updateToolInfo();
}

void MainWindow::setVisibleOnly(bool on) {
  visible_only_ = on;
  actions_->action("VisibleOnlyAction")->setChecked(on);  // no signal when it already is
}

void MainWindow::setIncludeHidden(bool on) {
  include_hidden_ = on;
  actions_->action("IncludeHiddenAction")->setChecked(on);
}

std::vector<uint32_t> MainWindow::rangeBrushPoints(int row, int col) {
  if (!current_) return {};
  const RangeImage& image = current_->image;
  if (row < 0 || col < 0 || row >= image.height() || col >= image.width()) return {};
  // The brush sweeps from the stroke's previous sample, so a fast drag leaves no gaps.
  const QPoint from = last_range_sample_.value_or(QPoint(col, row));
  last_range_sample_ = QPoint(col, row);
  const std::vector<int> pixels = brushStrokePixels(image, from.y(), from.x(), row, col,
                                                    BrushOptions().radiusPixels(brush_radius_));
  return editablePointsOfPixels(image, pixels, HiddenPointOptions().includeHidden(include_hidden_),
                                editable_);
}

void MainWindow::connectRangeTools() {
  RangeImageView* range = rangeView();
  connect(range, &RangeImageView::brushPressed, this,
          [this](int row, int col, Qt::KeyboardModifiers modifiers) {
            editing_->beginStroke(strokeModeFor(modifiers));
            last_range_sample_.reset();
            editing_->strokePoints(rangeBrushPoints(row, col));
          });
  connect(range, &RangeImageView::brushMoved, this, [this](int row, int col) {
    if (editing_->inStroke()) editing_->strokePoints(rangeBrushPoints(row, col));
  });
  connect(range, &RangeImageView::brushReleased, editing_, &AnnotationController::endStroke);
  connect(
      range, &RangeImageView::lassoFinished, this,
      [this](std::vector<float> xs, std::vector<float> ys, Qt::KeyboardModifiers modifiers) {
        if (!current_) return;
        PixelPolygon polygon{std::move(xs), std::move(ys)};
        Result<std::vector<int>> pixels = lassoPixels(current_->image, polygon);
        if (!pixels) return;
        editing_->applyToPoints(
            strokeModeFor(modifiers),
            editablePointsOfPixels(current_->image, pixels.value(),
                                   HiddenPointOptions().includeHidden(include_hidden_), editable_));
      });
  connect(
      range, &RangeImageView::fillRequested, this,
      [this](int row, int col, Qt::KeyboardModifiers modifiers) {
        if (!current_) return;
        // Neighbours join while their ranges differ by at most 0.3 m (RegionFillOptions).
        Result<std::vector<int>> pixels =
            regionFillPixels(current_->image, row, col, RegionFillOptions());
        if (!pixels) return;
        editing_->applyToPoints(
            strokeModeFor(modifiers),
            editablePointsOfPixels(current_->image, pixels.value(),
                                   HiddenPointOptions().includeHidden(include_hidden_), editable_));
      });
  connect(range, &RangeImageView::brushRadiusWheel, this,
          [this](int steps) { setBrushRadius(brush_radius_ + steps); });
}

void MainWindow::beginCloudStroke() {
  stroke_projection_ = cloud_view_->projectDrawnPoints();
  stroke_eligible_.clear();
  if (visible_only_) {
    stroke_eligible_ = depthVisiblePoints(stroke_projection_, cloud_view_->renderedDepth());
  }
}

void MainWindow::connectCloudTools() {
  cloud_view_->setBrushOutlineRadius(kCloudBrushScale * brush_radius_);
  // Each sample sweeps the brush from the previous one, so a fast drag leaves no gaps.
  auto brush_at = [this](QPointF pos) {
    const float ratio = static_cast<float>(cloud_view_->devicePixelRatioOfView());
    const QPointF from = last_cloud_sample_;
    last_cloud_sample_ = pos;
    return pointsInScreenStroke(
        stroke_projection_, stroke_eligible_, static_cast<float>(from.x()) * ratio,
        static_cast<float>(from.y()) * ratio, static_cast<float>(pos.x()) * ratio,
        static_cast<float>(pos.y()) * ratio, kCloudBrushScale * brush_radius_ * ratio);
  };
  connect(cloud_view_->toolInput(), &CloudToolInput::brushPressed, this,
          [this, brush_at](QPointF pos, Qt::KeyboardModifiers modifiers) {
            beginCloudStroke();
            last_cloud_sample_ = pos;
            editing_->beginStroke(strokeModeFor(modifiers));
            editing_->strokePoints(brush_at(pos));
          });
  connect(cloud_view_->toolInput(), &CloudToolInput::brushMoved, this,
          [this, brush_at](QPointF pos) {
            if (editing_->inStroke()) editing_->strokePoints(brush_at(pos));
          });
  connect(cloud_view_->toolInput(), &CloudToolInput::brushReleased, editing_,
          &AnnotationController::endStroke);
  connect(cloud_view_->toolInput(), &CloudToolInput::lassoFinished, this,
          [this](std::vector<float> xs, std::vector<float> ys, Qt::KeyboardModifiers modifiers) {
            beginCloudStroke();
            editing_->applyToPoints(strokeModeFor(modifiers),
                                    pointsInDrawnShape(stroke_projection_, stroke_eligible_,
                                                       DrawnShape::polygon(xs, ys),
                                                       cloud_view_->devicePixelRatioOfView()));
          });
  connect(cloud_view_->toolInput(), &CloudToolInput::boxFinished, this,
          [this](QRectF box, Qt::KeyboardModifiers modifiers) {
            beginCloudStroke();
            editing_->applyToPoints(strokeModeFor(modifiers),
                                    pointsInDrawnShape(stroke_projection_, stroke_eligible_,
                                                       DrawnShape::box(box.left(), box.top(),
                                                                       box.right(), box.bottom()),
                                                       cloud_view_->devicePixelRatioOfView()));
          });
  connect(cloud_view_->toolInput(), &CloudToolInput::brushRadiusWheel, this,
          [this](int steps) { setBrushRadius(brush_radius_ + steps); });
}

void MainWindow::openDocument() {
  if (!current_) return;
  if (!current_->hasLabels() && !current_->hasPrediction()) {
    // Nothing labelled yet: the views colour by the (empty) labels being made.
    auto unlabelled = std::make_shared<ViewedScan>(*current_);
    unlabelled->labels = PanopticLabels(std::vector<uint32_t>(current_->pointCount(), 0u));
    unlabelled->labels_blank = true;
    replaceCurrentScan(unlabelled);
  }
  editing_->open(current_, current_->entry.label_path);
  if (const AnnotationDocument* doc = editing_->document(); doc && !doc->provenanceNote().empty()) {
    status_->setWarning(QString::fromStdString(doc->provenanceNote()));
  }
  refreshEditingPanels();
}

bool MainWindow::resolveUnsavedChanges() {
  if (!editing_->isDirty()) return true;
  QString answer = options_.unsaved_answer;
  if (answer.isEmpty() && !options_.error_dialogs) answer = "cancel";  // nobody to ask: keep
  if (answer.isEmpty()) {
    const auto choice = QMessageBox::warning(
        this, tr("Unsaved changes"),
        tr("%1 has unsaved edits.").arg(QString::fromStdString(editing_->document()->labelPath())),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    answer = choice == QMessageBox::Save      ? "save"
             : choice == QMessageBox::Discard ? "discard"
                                              : "cancel";
  }
  if (answer == "save") return saveLabels();
  if (answer == "discard") {
    // Another window (aggregation) may show the same document: take the edits out of it, not
    // only out of this window, so that nobody shows or saves them any more.
    const Status reverted = editing_->document()->revertToSaved();
    if (!reverted) status_->setWarning(QString::fromStdString(reverted.message()));
    const int index = current_index_;
    editing_->close(true);
    if (reverted || !registry_->find(current_->entry.label_path)) {
      changeScanState(index, [](ScanState& state) { state.edited = false; });
    }
    return true;
  }
  return false;
}

QString MainWindow::askAboutDiskChange(const QString& label_path) {
  QString answer = options_.disk_change_answer;
  if (answer.isEmpty() && !options_.error_dialogs) return "cancel";  // nobody to ask: keep all
  if (!answer.isEmpty()) return answer;
  QMessageBox box(QMessageBox::Warning, tr("Label file changed on disk"),
                  tr("%1 was changed on disk since it was read (by another window or program). "
                     "Saving now would replace those labels.")
                      .arg(label_path),
                  QMessageBox::Cancel, this);
  QPushButton* theirs = box.addButton(tr("Keep theirs"), QMessageBox::DestructiveRole);
  QPushButton* overwrite = box.addButton(tr("Overwrite"), QMessageBox::AcceptRole);
  QPushButton* copy = box.addButton(tr("Save a copy"), QMessageBox::ActionRole);
  box.setDefaultButton(copy);
  box.exec();
  return box.clickedButton() == theirs      ? "theirs"
         : box.clickedButton() == overwrite ? "overwrite"
         : box.clickedButton() == copy      ? "copy"
                                            : "cancel";
}

void MainWindow::setReadOnly(const QString& reason) {
  save_blocked_ = reason;
  if (current_) editing_->setReadOnly(current_->entry.label_path, reason);
}

bool MainWindow::saveLabels() {
  AnnotationDocument* current_doc = editing_->document();
  if (!current_doc) return false;
  if (!save_blocked_.isEmpty()) {
    status_->setWarning(save_blocked_);
    return false;
  }
  auto on_change = AnnotationDocument::OnDiskChange::kRefuse;
  if (Result<bool> changed = current_doc->labelFileChangedOnDisk(); changed && *changed) {
    const QString path = QString::fromStdString(current_doc->labelPath());
    const QString answer = askAboutDiskChange(path);
    if (answer == "theirs") {
      reloadLabelsFromDisk(current_index_);
      status_->setWarning(tr("reloaded %1 from disk; the edits were dropped").arg(path));
      return true;
    }
    if (answer == "copy") {
      const QString copy = QString::fromStdString(mineCopyPath(path.toStdString()));
      // The document stays the scan's: its edits are still not in the scan's label file, so the
      // navigator keeps following it and the next save asks again.
      if (!editing_->saveCopy(copy.toStdString())) return false;
      status_->setWarning(
          tr("%1 changed on disk: the edits were saved to %2 (not in the scan's label file)")
              .arg(path, copy));
      return true;
    }
    if (answer != "overwrite") {
      status_->setWarning(tr("%1 changed on disk: not saved (the edits are kept)").arg(path));
      return false;
    }
    on_change = AnnotationDocument::OnDiskChange::kOverwrite;
  }
  if (!editing_->save(on_change)) return false;
  const AnnotationDocument* doc = editing_->document();
  // The cache must show the saved labels when the user comes back to this scan.
  auto saved = std::make_shared<ViewedScan>(*current_);
  saved->labels = doc->labels();
  saved->labels_blank = false;
  replaceCurrentScan(saved);
  if (current_index_ >= 0) {
    edited_scans_[current_index_] = doc->labelPath();
    changeScanState(current_index_, [](ScanState& state) { state.noteSaved(); });
  }
  status_->setWarning(tr("saved %1").arg(QString::fromStdString(doc->labelPath())));
  return true;
}

bool MainWindow::saveLabelsToDataset(const QString& dataset_folder) {
  if (!current_ || !editing_->hasDocument()) return false;
  const ScanEntry& entry = current_->entry;
  const QString folder =
      QDir(dataset_folder)
          .filePath(QString("sequences/%1/labels").arg(QString::fromStdString(entry.sequence)));
  if (!QDir().mkpath(folder)) {
    errors_->report(folder, tr("cannot create the folder; the edits are kept"));
    return false;
  }
  const std::string path =
      QDir(folder).filePath(QString::fromStdString(entry.frame) + ".label").toStdString();
  if (!editing_->saveAs(path)) return false;
  if (current_index_ >= 0) edited_scans_[current_index_] = path;
  status_->setWarning(tr("saved %1").arg(QString::fromStdString(path)));
  return true;
}

bool MainWindow::exportRunning() const { return export_watcher_->isRunning(); }

bool MainWindow::exportEditedScans(const QString& folder) {
  if (exportRunning() || !catalogue_ || !current_) return false;
  std::vector<ExportItem> items;
  const std::string sequence = current_->entry.sequence;
  for (const auto& [index, label_path] : edited_scans_) {
    const ScanEntry& entry = catalogue_->entries()[static_cast<std::size_t>(index)];
    if (entry.sequence != sequence) continue;
    items.push_back({entry.sequence, entry.frame, entry.scan_path, label_path});
  }
  if (items.empty()) {
    errors_->report(
        folder,
        tr("no saved edits in sequence %1 to export").arg(QString::fromStdString(sequence)));
    return false;
  }
  auto* progress = new QProgressDialog(tr("Exporting %1 scan(s)...").arg(items.size()),
                                       tr("Cancel"), 0, static_cast<int>(items.size()), this);
  progress->setAttribute(Qt::WA_DeleteOnClose);
  progress->setMinimumDuration(500);
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  connect(progress, &QProgressDialog::canceled, this, [cancelled] { *cancelled = true; });
  connect(export_watcher_, &QFutureWatcher<Status>::finished, progress, &QProgressDialog::close);
  QPointer<QProgressDialog> bar(progress);
  status_->setLoading(tr("exporting to %1").arg(folder));
  export_folder_ = folder;
  *exported_count_ = 0;
  export_watcher_->setFuture(QtConcurrent::run(
      [items, out = folder.toStdString(), bar, cancelled, count = exported_count_] {
        const Result<std::size_t> exported =
            exportScans(items, out, [bar, cancelled](std::size_t done, std::size_t) {
              QMetaObject::invokeMethod(
                  qApp,
                  [bar, done] {
                    if (bar) bar->setValue(static_cast<int>(done));
                  },
                  Qt::QueuedConnection);
              return !*cancelled;
            });
        if (exported) *count = *exported;
        return exported.status();
      }));
  return true;
}

int MainWindow::indexOfLabelFile(const std::string& label_path) const {
  if (!catalogue_) return -1;
  const std::string catalogue_id = catalogue_->path() + "#" + std::to_string(catalogue_->size());
  if (label_file_index_of_ != catalogue_id) {
    label_file_index_.clear();
    const auto& entries = catalogue_->entries();
    for (std::size_t i = 0; i < entries.size(); ++i) {
      label_file_index_.emplace(AnnotationRegistry::keyOf(entries[i].label_path),
                                static_cast<int>(i));
    }
    label_file_index_of_ = catalogue_id;
  }
  auto it = label_file_index_.find(AnnotationRegistry::keyOf(label_path));
  return it == label_file_index_.end() ? -1 : it->second;
}

void MainWindow::onSharedDocumentChanged(const std::string& label_path,
                                         const DocumentChange& change) {
  if (!catalogue_) return;
  // Every window's edits, undos, recoveries and saves of a scan pass here: "edited" follows
  // whether the document holds edits no save has written (an undo back to the saved labels
  // clears it).
  // A Save As wrote another dataset's file: this scan's own label file is what it was.
  const auto doc = registry_->find(label_path);
  const bool saved_elsewhere =
      doc && AnnotationRegistry::keyOf(doc->labelPath()) != AnnotationRegistry::keyOf(label_path);
  changeScanState(indexOfLabelFile(label_path), [&change, saved_elsewhere](ScanState& state) {
    if (change.kind == DocumentChange::Kind::kSaved && !saved_elsewhere) {
      state.noteSaved();
    } else {
      state.edited = change.dirty;
      if (change.kind == DocumentChange::Kind::kSaved) state.saved = true;
    }
  });
}

void MainWindow::noteSavedLabelFiles(const QStringList& label_paths) {
  if (!catalogue_) return;
  for (const QString& saved : label_paths) {
    const int index = indexOfLabelFile(saved.toStdString());
    if (index < 0) continue;
    const auto i = static_cast<std::size_t>(index);
    edited_scans_[index] = catalogue_->entries()[i].label_path;
    changeScanState(index, [](ScanState& state) { state.noteSaved(); });
    const AnnotationDocument* doc = editing_->document();
    if (index == current_index_ && doc &&
        AnnotationRegistry::keyOf(doc->labelPath()) ==
            AnnotationRegistry::keyOf(saved.toStdString())) {
      // The scan on screen is the document that was saved: only the cache needs its labels.
      auto fresh = std::make_shared<ViewedScan>(*current_);
      fresh->labels = doc->labels();
      fresh->labels_blank = false;
      replaceCurrentScan(fresh);
      continue;
    }
    // A cached copy (or a document of another file) follows the file unless it has edits of
    // its own: then its next save finds the file changed and asks.
    if (index != current_index_ || !editing_->isDirty()) reloadLabelsFromDisk(index);
  }
}

void MainWindow::reloadLabelsFromDisk(int index) {
  if (!catalogue_ || index < 0 || index >= static_cast<int>(catalogue_->size())) return;
  ViewedScanPtr base = index == current_index_ ? current_ : loader_->cached(index);
  if (!base) return;  // not loaded: the next load reads the file anyway
  auto fresh = std::make_shared<ViewedScan>(*base);
  Result<PanopticLabels> read = readLabelFile(fresh->entry.label_path, fresh->pointCount());
  if (!read) {
    errors_->report(QString::fromStdString(fresh->entry.label_path),
                    QString::fromStdString(read.message()));
    return;
  }
  fresh->labels = std::move(*read);
  fresh->labels_blank = false;
  loader_->replace(index, fresh);
  changeScanState(index, [](ScanState& state) { state.labelled = true; });
  if (index != current_index_) return;
  editing_->close(true);
  current_ = fresh;
  openDocument();
  const bool dirty = editing_->isDirty();  // another window may hold edits of this file
  changeScanState(index, [dirty](ScanState& state) { state.edited = dirty; });
  recolour();
}

void MainWindow::onLabelsChanged(const std::vector<uint32_t>& points) {
  const AnnotationDocument* doc = editing_->document();
  if (!current_ || !doc || point_colours_.size() != current_->pointCount()) return;
  if (display_labels_ || !display_mask_.empty()) {
    recolour();  // an overlay (prediction preview) decides the colours: redraw it whole
    panel_refresh_->start();
    return;
  }
  const ColourPatch patch =
      patchColours(mode_, *current_, doc->labels(), points, schema_, colouring_,
                   class_panel_->visibility(), edit_filters_->filters(), point_colours_, editable_);
  cloud_view_->updatePointColours(patch.points, patch.point_colours);
  if (patch.visibility_changed) {
    cloud_view_->setVisiblePoints(editable_);
    editing_->setEditable(editable_);
  }
  rangeView()->setPixelColours(patch.pixels, patch.pixel_colours);
  cloud_view_->requestRender();
  panel_refresh_->start();
  updateCursorInfo();  // the hovered pixel may have just changed class
}

bool MainWindow::editingPanelsPending() const {
  return panel_refresh_ && panel_refresh_->isActive();
}

void MainWindow::refreshEditingPanels() {
  const AnnotationDocument* doc = editing_->document();
  if (!doc || !current_) {
    instance_panel_->clear();
    return;
  }
  class_panel_->setCounts(countPointsPerClass(doc->labels()));
  cloud_view_->setInstanceBoxes(instanceBoxes(current_->scan, doc->labels(), schema_), schema_);
  instance_panel_->setInstances(doc->labels(), doc->provenance(), current_->confidence);
  cloud_view_->requestRender();
}

void MainWindow::updateHistoryActions() {
  const AnnotationDocument* doc = editing_->document();
  const bool can_undo = doc && doc->canUndo(), can_redo = doc && doc->canRedo();
  QAction* undo = undoAction();
  QAction* redo = redoAction();
  undo->setEnabled(can_undo);
  redo->setEnabled(can_redo);
  undo->setText(can_undo ? tr("&Undo %1").arg(QString::fromStdString(doc->undoName()))
                         : tr("&Undo"));
  redo->setText(can_redo ? tr("&Redo %1").arg(QString::fromStdString(doc->redoName()))
                         : tr("&Redo"));
  actions_->action("SaveLabelsAction")->setEnabled(doc != nullptr);
  actions_->action("SaveLabelsToDatasetAction")->setEnabled(doc != nullptr);
  setWindowModified(doc && doc->isDirty());
}

void MainWindow::frameInstance(const InstanceRef& instance) {
  const AnnotationDocument* doc = editing_->document();
  if (!doc) return;
  framePoints(cloud_view_, doc->scan(), instanceMembers(doc->labels(), instance));
}

}  // namespace lps

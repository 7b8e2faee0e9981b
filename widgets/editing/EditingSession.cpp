#include "widgets/editing/EditingSession.h"

#include <QAction>
#include <QMessageBox>
#include <QTimer>
#include <algorithm>

#include "model/annotation/SplitPlane.h"
#include "model/schema/LabelSchema.h"
#include "model/viewing/ClassVisibility.h"
#include "model/viewing/InstanceBoxes.h"
#include "widgets/actions/ActionTable.h"
#include "widgets/classes/ClassPanelDock.h"
#include "widgets/cloudview/CameraFraming.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/EditFilterDock.h"
#include "widgets/editing/EditTool.h"
#include "widgets/editing/EditedScansExport.h"
#include "widgets/editing/InstancePanelDock.h"
#include "widgets/editing/ToolStrokes.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/window/ErrorReporter.h"
#include "widgets/window/StudioHost.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {

namespace {
constexpr int kPanelRefreshMs = 150;  // instance list and counts follow a stroke, not a sample
}  // namespace

EditingSession* EditingSession::install(StudioHost* window) {
  if (auto* existing =
          window->findChild<EditingSession*>("EditingSession", Qt::FindDirectChildrenOnly)) {
    return existing;
  }
  return new EditingSession(window);
}

EditingSession::EditingSession(StudioHost* window) : QObject(window), window_(window) {
  setObjectName("EditingSession");
  createEditing();
  connectInstancePanel();
  strokes_ = new ToolStrokes(
      controller_, window_->rangeView(), window_->cloudView(), &tools_,
      [window] { return window->currentScan(); }, this);
  connect(strokes_, &ToolStrokes::brushRadiusWheel, this,
          [this](int steps) { setBrushRadius(tools_.brush_radius + steps); });
  updateToolInfo();  // the tool is named from the start, not only once it changes
}

void EditingSession::createEditing() {
  const StudioOptions& options = window_->options();
  controller_ = new AnnotationController(window_->schema(), options.editing, this);
  controller_->setRegistry(registry_.get());
  registry_->addListener([this](const std::string& label_path, const DocumentChange& change) {
    onSharedDocumentChanged(label_path, change);
  });
  using Choice = AnnotationController::RecoveryChoice;
  controller_->setRecoveryQuestion([this](const QString& label_path) {
    const QString& answer = window_->options().recovery_answer;
    if (!answer.isEmpty()) return answer == "recover" ? Choice::kRecover : Choice::kDiscard;
    // Without dialogs (tests, screenshots) nobody can answer: the journal waits for a session.
    if (!window_->options().error_dialogs) return Choice::kKeep;
    const auto button = QMessageBox::question(
        window_, tr("Recover edits"),
        tr("%1 has unsaved edits from an earlier session (autosave journal). Recover them?")
            .arg(label_path),
        QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel, QMessageBox::Yes);
    return button == QMessageBox::Yes  ? Choice::kRecover
           : button == QMessageBox::No ? Choice::kDiscard
                                       : Choice::kKeep;
  });
  palette_ = new ClassPaletteDock(window_);
  palette_->setSchema(window_->schema());
  instance_panel_ = new InstancePanelDock(window_);
  instance_panel_->setSchema(window_->schema());
  edit_filters_ = new EditFilterDock(window_);
  // Instances and filters share the class panel's place as tabs: the window must still fit
  // a small screen (and the 900 x 600 screenshots).
  window_->addDockWidget(Qt::LeftDockWidgetArea, palette_);
  window_->tabifyDockWidget(window_->classPanel(), instance_panel_);
  window_->tabifyDockWidget(window_->classPanel(), edit_filters_);
  window_->classPanel()->raise();
  controller_->setCurrentClass(palette_->currentClass());
  connect(palette_, &ClassPaletteDock::currentClassChanged, controller_,
          &AnnotationController::setCurrentClass);

  StudioStatusBar* status = window_->studioStatusBar();
  ErrorReporter* errors = window_->errors();
  connect(controller_, &AnnotationController::historyChanged, this,
          &EditingSession::updateHistoryActions);
  connect(controller_, &AnnotationController::editRejected, status,
          [status](const QString& message) { status->setWarning(message); });
  connect(controller_, &AnnotationController::saveFailed, errors,
          [errors](const QString& file, const QString& message) {
            errors->report(file, tr("not saved, the edits are kept: %1").arg(message));
          });
  connect(
      controller_, &AnnotationController::autosaveProblem, status,
      [status](const QString& message) { status->setWarning(tr("autosave: %1").arg(message)); });
  connect(controller_, &AnnotationController::recovered, status, [status](int records, int points) {
    status->setWarning(tr("recovered %1 edit(s) on %2 point(s) from the autosave journal")
                           .arg(records)
                           .arg(points));
  });

  panel_refresh_ = new QTimer(this);
  panel_refresh_->setSingleShot(true);
  panel_refresh_->setInterval(kPanelRefreshMs);
  connect(panel_refresh_, &QTimer::timeout, this, &EditingSession::refreshEditingPanels);
  // The window recolours the edited points; the panels follow once the stroke pauses.
  connect(controller_, &AnnotationController::labelsChanged, panel_refresh_,
          [this] { panel_refresh_->start(); });

  export_ = new EditedScansExport(window_);
  connect(export_, &EditedScansExport::finished, this, [this](bool ok, const QString& message) {
    if (!ok) window_->errors()->report(tr("export"), message);
    window_->studioStatusBar()->setLoading(QString());
    if (ok) window_->studioStatusBar()->setWarning(message);
    emit exportFinished(ok, message);
  });
}

void EditingSession::connectInstancePanel() {
  connect(instance_panel_, &InstancePanelDock::instanceActivated, this,
          [this](InstanceRef instance) { controller_->setActiveInstance(instance); });
  connect(instance_panel_, &InstancePanelDock::frameRequested, this,
          &EditingSession::frameInstance);
  connect(instance_panel_, &InstancePanelDock::mergeRequested, this,
          [this](std::vector<InstanceRef> instances) {
            if (auto* doc = controller_->document())
              runInstanceOperation(doc->mergeInstances(instances));
          });
  connect(instance_panel_, &InstancePanelDock::splitRequested, this,
          [this](InstanceRef instance, float distance) {
            auto* doc = controller_->document();
            if (!doc) return;
            auto parts = doc->splitInstanceByConnectivity(instance, distance,
                                                          instance_panel_->minimumInstanceSize());
            runInstanceOperation(parts ? Status::ok() : Status(parts.error()));
          });
  connect(instance_panel_, &InstancePanelDock::planeSplitRequested, this, [this](InstanceRef ref) {
    auto* doc = controller_->document();
    if (!doc) return;
    const auto plane = crossSplitPlane(doc->scan(), instanceMembers(doc->labels(), ref));
    if (!plane) return;
    auto part = doc->splitInstanceByPlane(ref, *plane);
    runInstanceOperation(part ? Status::ok() : Status(part.error()));
  });
  connect(instance_panel_, &InstancePanelDock::deleteRequested, this, [this](InstanceRef ref) {
    if (auto* doc = controller_->document()) runInstanceOperation(doc->deleteInstance(ref, 0));
  });
}

void EditingSession::runInstanceOperation(const Status& status) {
  (void)controller_->check(status);  // a failure is reported by the controller's signal
  refreshEditingPanels();
}

void EditingSession::setEditTool(EditTool tool) {
  edit_tool_ = tool;
  if (QAction* action = window_->actionTable().action(editToolActionId(tool))) {
    action->setChecked(true);
  }
  const RangeTool range = tool == EditTool::kBrush     ? RangeTool::kBrush
                          : tool == EditTool::kPolygon ? RangeTool::kLasso
                          : tool == EditTool::kFill    ? RangeTool::kFill
                                                       : RangeTool::kNone;
  const CloudTool cloud = tool == EditTool::kBrush     ? CloudTool::kBrush
                          : tool == EditTool::kPolygon ? CloudTool::kLasso
                          : tool == EditTool::kBox     ? CloudTool::kBox
                                                       : CloudTool::kNone;
  window_->rangeView()->setTool(range);
  window_->cloudView()->setTool(cloud);
  updateToolInfo();
  emit editToolChanged(tool);
}

void EditingSession::updateToolInfo() {
  const QString name = edit_tool_ == EditTool::kBrush     ? tr("brush")
                       : edit_tool_ == EditTool::kPolygon ? tr("polygon")
                       : edit_tool_ == EditTool::kBox     ? tr("box")
                       : edit_tool_ == EditTool::kFill    ? tr("fill")
                                                          : tr("navigate");
  window_->studioStatusBar()->setToolInfo(
      edit_tool_ == EditTool::kBrush
          ? tr("tool: %1, radius %2 px").arg(name).arg(double(tools_.brush_radius))
          : tr("tool: %1").arg(name));
}

void EditingSession::setBrushRadius(float pixels) {
  tools_.brush_radius = std::clamp(pixels, 0.f, 50.f);
  window_->rangeView()->setBrushRadius(tools_.brush_radius);
  strokes_->updateCloudBrushOutline();
  updateToolInfo();
}

void EditingSession::setVisibleOnly(bool on) {
  tools_.visible_only = on;
  window_->actionTable().action("VisibleOnlyAction")->setChecked(on);  // no signal if it is
}

void EditingSession::setIncludeHidden(bool on) {
  tools_.include_hidden = on;
  window_->actionTable().action("IncludeHiddenAction")->setChecked(on);
}

bool EditingSession::panelsPending() const { return panel_refresh_->isActive(); }

void EditingSession::refreshEditingPanels() {
  const AnnotationDocument* doc = controller_->document();
  const ViewedScanPtr& current = window_->currentScan();
  if (!doc || !current) {
    instance_panel_->clear();
    return;
  }
  PointCloudView* cloud = window_->cloudView();
  window_->classPanel()->setCounts(countPointsPerClass(doc->labels()));
  cloud->setInstanceBoxes(instanceBoxes(current->scan, doc->labels(), window_->schema()),
                          window_->schema());
  instance_panel_->setInstances(doc->labels(), doc->provenance(), current->confidence);
  cloud->requestRender();
}

void EditingSession::updateHistoryActions() {
  const AnnotationDocument* doc = controller_->document();
  const bool can_undo = doc && doc->canUndo(), can_redo = doc && doc->canRedo();
  QAction* undo = window_->undoAction();
  QAction* redo = window_->redoAction();
  undo->setEnabled(can_undo);
  redo->setEnabled(can_redo);
  undo->setText(can_undo ? tr("&Undo %1").arg(QString::fromStdString(doc->undoName()))
                         : tr("&Undo"));
  redo->setText(can_redo ? tr("&Redo %1").arg(QString::fromStdString(doc->redoName()))
                         : tr("&Redo"));
  window_->actionTable().action("SaveLabelsAction")->setEnabled(doc != nullptr);
  window_->actionTable().action("SaveLabelsToDatasetAction")->setEnabled(doc != nullptr);
  window_->setWindowModified(doc && doc->isDirty());
}

void EditingSession::frameInstance(const InstanceRef& instance) {
  const AnnotationDocument* doc = controller_->document();
  if (!doc) return;
  framePoints(window_->cloudView(), doc->scan(), instanceMembers(doc->labels(), instance));
}

}  // namespace lps

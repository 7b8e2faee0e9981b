// Menus, tool bar and shortcuts of the main window.

#include <QActionGroup>
#include <QApplication>
#include <QColorDialog>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QToolBar>

#include "widgets/actions/ActionTable.h"
#include "widgets/actions/KeyMap.h"
#include "widgets/classes/ClassPanelDock.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/EditFilterDock.h"
#include "widgets/editing/EditingSession.h"
#include "widgets/editing/InstancePanelDock.h"
#include "widgets/editing/PaletteKeyActions.h"
#include "widgets/navigator/ScanNavigatorDock.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/studio/MainWindow.h"
#include "widgets/studio/RangeImagePanel.h"
#include "widgets/window/ErrorReporter.h"

namespace lps {

namespace {

QString modeTitle(ColourMode mode) {
  switch (mode) {
    case ColourMode::kSemantic:
      return QObject::tr("&Semantic classes");
    case ColourMode::kInstance:
      return QObject::tr("&Instances");
    case ColourMode::kRange:
      return QObject::tr("&Range");
    case ColourMode::kIntensity:
      return QObject::tr("In&tensity");
    case ColourMode::kConfidence:
      return QObject::tr("&Confidence");
    case ColourMode::kError:
      return QObject::tr("&Error");
    case ColourMode::kReview:
      return QObject::tr("Re&view errors");
  }
  return QString();
}

// What a colour mode needs that a scan may lack; empty when every scan has it.
QString modeRequirement(ColourMode mode) {
  if (mode == ColourMode::kConfidence) return QObject::tr("needs a model");
  if (mode == ColourMode::kError) return QObject::tr("needs labels and a prediction");
  if (mode == ColourMode::kReview) return QObject::tr("needs a review");
  return QString();
}

QString colourModeActionId(ColourMode mode) {
  return QString("ColourBy%1Action").arg(QString::fromStdString(colourModeName(mode)));
}

}  // namespace

QString colourModeActionText(ColourMode mode, bool available) {
  const QString requirement = modeRequirement(mode);
  if (available || requirement.isEmpty()) return modeTitle(mode);
  return QObject::tr("%1 (%2)").arg(modeTitle(mode), requirement);
}

// The window's action table: every action of the main window with its text, keys, place in
// the menus and the tool bar, what it does and its words in the key map (F1, README).
ActionTableRows MainWindow::actionRows() {
  const QString file = tr("&File"), edit = tr("&Edit"), view = tr("&View"), model = tr("&Model"),
                help = tr("&Help");
  const QString colours = view + "/" + tr("&Colour by"), camera = view + "/" + tr("C&amera");
  ActionTableRows rows;
  auto add = [&rows](const QString& id, const QString& text) -> ActionSpec& {
    rows.emplace_back(id, text);
    return rows.back();
  };
  // File
  add("OpenDatasetAction", tr("Open &dataset..."))
      .key(QKeySequence::Open)
      .inMenu(file)
      .toolBar(1)
      .describe(tr("open dataset"))
      .does([this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, tr("Open dataset"), folderBesideDataset());
        if (!dir.isEmpty()) openPath(dir);
      });
  add("OpenScanAction", tr("Open &scan..."))
      .key(QKeySequence(tr("Ctrl+Shift+O")))
      .inMenu(file)
      .toolBar(1)
      .describe(tr("open scan"))
      .does([this] {
        const QString file_name =
            QFileDialog::getOpenFileName(this, tr("Open scan"), sequenceFolder(),
                                         tr("Point clouds (*.bin *.pcd);;All files (*)"));
        if (!file_name.isEmpty()) openPath(file_name);
      });
  add("SaveLabelsAction", tr("&Save labels"))
      .key(QKeySequence(tr("Ctrl+S")))
      .inMenu(file)
      .describe(tr("save labels"))
      .does([this] { (void)session_->saveLabels(); });  // a failed save reports itself
  add("SaveLabelsToDatasetAction", tr("Save labels &to dataset..."))
      .key(QKeySequence(tr("Ctrl+Shift+S")))
      .inMenu(file)
      .describe(tr("save labels into another dataset"))
      .does([this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Output dataset folder"),
                                                              folderBesideDataset());
        if (!dir.isEmpty()) session_->saveLabelsToDataset(dir);
      });
  add("ExportEditedScansAction", tr("&Export edited scans..."))
      .key(QKeySequence(tr("Ctrl+E")))
      .inMenu(file)
      .describe(tr("export the edited scans of the sequence"))
      .does([this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, tr("Export to folder"), folderBesideDataset());
        if (!dir.isEmpty()) session_->exportEditedScans(dir);
      });
  add("SaveScreenshotAction", tr("Save screens&hot...")).inMenu(file).separated().does([this] {
    const QString file_name = QFileDialog::getSaveFileName(this, tr("Save screenshot"),
                                                           "lps-studio.png", tr("PNG (*.png)"));
    if (!file_name.isEmpty() && !screenshot().save(file_name)) {
      errors_->report(file_name, tr("the image could not be written"));
    }
  });
  add("QuitAction", tr("&Quit"))
      .key(QKeySequence::Quit)
      .inMenu(file)
      .separated()
      .describe(tr("quit"))
      .does([this] { close(); });

  // Edit
  add("UndoAction", tr("&Undo"))
      .key(QKeySequence(tr("Ctrl+Z")))
      .inMenu(edit)
      .describe(tr("undo (the Edit menu names the step)"))
      .does([this] { (void)editing()->undo(); });
  add("RedoAction", tr("&Redo"))
      .key(QKeySequence(tr("Ctrl+Shift+Z")))
      .key(QKeySequence(tr("Ctrl+Y")))
      .inMenu(edit)
      .describe(tr("redo"))
      .does([this] { (void)editing()->redo(); });
  add("ClearSelectionAction", tr("Clear &selection"))
      .key(QKeySequence(Qt::Key_Escape))
      .inMenu(edit)
      .separated()
      .describe(tr("clear the selection (with K on, also its clicks)"))
      .does([this] { selection_->clearSelection(); });
  add("ShowAllClassesAction", tr("Show &all classes")).inMenu(edit).does([this] {
    class_panel_->showAll();
  });
  const std::pair<EditTool, QStringList> tools[] = {
      {EditTool::kNavigate, {tr("&Navigate (camera)"), "0", tr("navigate (camera)")}},
      {EditTool::kBrush, {tr("&Brush"), "1", tr("brush")}},
      {EditTool::kPolygon, {tr("&Polygon / lasso"), "2", tr("polygon (lasso)")}},
      {EditTool::kBox, {tr("Bo&x select (3D)"), "3", tr("box select (3D)")}},
      {EditTool::kFill, {tr("Region &fill (range image)"), "4", tr("region fill (range image)")}}};
  for (const auto& [tool, words] : tools) {
    ActionSpec& row = add(editToolActionId(tool), words[0])
                          .key(QKeySequence(words[1]))
                          .inMenu(edit)
                          .choice("tools", tool == session_->editTool(),
                                  [this, t = tool] { session_->setEditTool(t); })
                          .describe(words[2]);
    if (tool == EditTool::kNavigate) row.separated();
  }
  add("LargerBrushAction", tr("Larger brush"))
      .key(QKeySequence(Qt::Key_BracketRight))
      .inMenu(edit)
      .describe(tr("larger brush"))
      .does([this] { session_->setBrushRadius(session_->brushRadius() + 1); });
  add("SmallerBrushAction", tr("Smaller brush"))
      .key(QKeySequence(Qt::Key_BracketLeft))
      .inMenu(edit)
      .describe(tr("smaller brush"))
      .does([this] { session_->setBrushRadius(session_->brushRadius() - 1); });
  add("VisibleOnlyAction", tr("3D tools: &visible points only"))
      .key(QKeySequence(tr("V")))
      .inMenu(edit)
      .describe(tr("3D tools: visible points only / through"))
      .toggle(session_->visibleOnly(), [this](bool on) { session_->setVisibleOnly(on); });
  add("IncludeHiddenAction", tr("Range image tools: include &hidden points"))
      .key(QKeySequence(tr("H")))
      .inMenu(edit)
      .describe(tr("range-image tools: include hidden points"))
      .toggle(session_->includeHidden(), [this](bool on) { session_->setIncludeHidden(on); });
  add("PaletteAllClassesAction", tr("Palette: &all classes of the schema"))
      .key(QKeySequence(tr("Ctrl+T")))
      .inMenu(edit)
      .describe(tr("palette: all classes of the schema / the 19 benchmark classes"))
      .toggle(false, [this](bool on) {
        session_->palette()->setMode(on ? PaletteMode::kAllClasses : PaletteMode::kBenchmark);
      });
  for (ActionSpec& row : paletteKeyRows(
           schema_, [this](uint32_t raw) { session_->palette()->setCurrentClass(raw); })) {
    rows.push_back(std::move(row));
  }

  // View
  const QString scan_help = tr("previous / next scan (asks first when there are unsaved edits)");
  // Left/Right step through scans, as in point_labeler.
  add("PreviousScanAction", tr("&Previous scan"))
      .key(QKeySequence(Qt::Key_Left))
      .inMenu(view)
      .toolBar(2)
      .describe(scan_help)
      .does([this] { showPrevious(); });
  add("NextScanAction", tr("&Next scan"))
      .key(QKeySequence(Qt::Key_Right))
      .inMenu(view)
      .toolBar(2)
      .describe(scan_help)
      .does([this] { showNext(); });
  int mode_key = 1;
  for (ColourMode mode : allColourModes()) {
    ActionSpec& row =
        add(colourModeActionId(mode), colourModeActionText(mode, false))
            .key(QKeySequence(QString("Alt+%1").arg(mode_key++)))
            .inMenu(colours)
            .toolBar(3)
            .choice("colour modes", mode == mode_, [this, mode] { setColourMode(mode); })
            .withData(QString::fromStdString(colourModeName(mode)))
            .describe(tr("colour mode: semantic, instance, range, intensity, "
                         "confidence, error, review errors (with a failure review "
                         "open)"));
    if (mode == allColourModes().front()) row.separated();
  }
  const QString camera_help = tr("bird's-eye, driver's view, orbit view, orbit animation");
  const std::pair<CameraPreset, QStringList> presets[] = {
      {CameraPreset::kBirdsEye, {"CameraBirdsEyeAction", tr("&Bird's-eye view"), "F5"}},
      {CameraPreset::kDriver, {"CameraDriverAction", tr("&Driver's view"), "F6"}},
      {CameraPreset::kOrbit, {"CameraOrbitAction", tr("&Orbit view"), "F7"}}};
  for (const auto& [preset, words] : presets) {
    add(words[0], words[1])
        .key(QKeySequence(words[2]))
        .inMenu(camera)
        .toolBar(4)
        .describe(camera_help)
        .does([this, p = preset] {
          cloud_view_->applyCameraPreset(p);
          cloud_view_->requestRender();
        });
  }
  add("OrbitAnimationAction", tr("Orbit &animation"))
      .key(QKeySequence(tr("F8")))
      .inMenu(camera)
      .describe(camera_help)
      .toggle(false, [this](bool on) { cloud_view_->setOrbiting(on); });
  add("InstanceBoxesAction", tr("Instance &boxes"))
      .key(QKeySequence(tr("B")))
      .inMenu(view)
      .toolBar(4)
      .describe(tr("instance boxes on/off"))
      .toggle(true, [this](bool on) {
        cloud_view_->setBoxesVisible(on);
        cloud_view_->requestRender();
      });
  const QString points_help = tr("larger / smaller points");
  auto resize_points = [this](double step) {
    return [this, step] {
      cloud_view_->setPointSize(cloud_view_->pointSize() + step);
      cloud_view_->requestRender();
    };
  };
  add("LargerPointsAction", tr("Larger points"))
      .key(QKeySequence(tr("+")))
      .inMenu(view)
      .describe(points_help)
      .does(resize_points(1.0));
  add("SmallerPointsAction", tr("Smaller points"))
      .key(QKeySequence(tr("-")))
      .inMenu(view)
      .describe(points_help)
      .does(resize_points(-1.0));
  add("BackgroundColourAction", tr("Background &colour...")).inMenu(view).does([this] {
    chooseBackgroundColour();
  });
  const QString rows_help = tr("taller / shorter range-image rows; mouse wheel zooms, drag pans");
  add("TallerRowsAction", tr("Taller range-image rows"))
      .key(QKeySequence(tr("Ctrl+Up")))
      .inMenu(view)
      .separated()
      .describe(rows_help)
      .does([this] { rangeView()->setRowStretch(rangeView()->rowStretch() + 1); });
  add("ShorterRowsAction", tr("Shorter range-image rows"))
      .key(QKeySequence(tr("Ctrl+Down")))
      .inMenu(view)
      .describe(rows_help)
      .does([this] { rangeView()->setRowStretch(rangeView()->rowStretch() - 1); });
  add("ResetRangeZoomAction", tr("Reset range-image zoom"))
      .key(QKeySequence(tr("Ctrl+0")))
      .inMenu(view)
      .describe(tr("reset range-image zoom"))
      .does([this] { rangeView()->resetView(); });
  // Off: one column per screen pixel, scrolling (QSettings "rangeFitWidth").
  add("FitRangeWidthAction", tr("Fit range image to &width"))
      .key(QKeySequence(tr("W")))
      .inMenu(view)
      .describe(tr("range image: fit to width / one column per screen pixel (scroll bar)"))
      .toggle(false, [this](bool on) {
        rangeView()->setScaleMode(on ? RangeScale::kFitWidth : RangeScale::kWholePixels);
      });
  const QString panes_help = tr("both views, maximise range image, maximise 3D view");
  const std::pair<Pane, QStringList> panes[] = {
      {Pane::kBoth, {"ShowBothViewsAction", tr("Show both views"), "Ctrl+1"}},
      {Pane::kRangeImage, {"MaximiseRangeImageAction", tr("Maximise range image"), "Ctrl+2"}},
      {Pane::kPointCloud, {"MaximiseCloudViewAction", tr("Maximise 3D view"), "Ctrl+3"}}};
  for (const auto& [pane, words] : panes) {
    ActionSpec& row = add(words[0], words[1])
                          .key(QKeySequence(words[2]))
                          .inMenu(view)
                          .describe(panes_help)
                          .does([this, p = pane] { showPane(p); });
    if (pane == Pane::kBoth) row.separated();
  }
  add("SplitVerticalAction", tr("Range image above 3D view"))
      .inMenu(view)
      .toggle(true, [this](bool vertical) {
        splitter_->setOrientation(vertical ? Qt::Vertical : Qt::Horizontal);
      });

  // Model
  add("LoadPredictionAction", tr("Load &predicted labels for this scan..."))
      .inMenu(model)
      .does([this] {
        const QString file_name = QFileDialog::getOpenFileName(
            this, tr("Predicted labels"), sequenceFolder(), tr("SemanticKITTI labels (*.label)"));
        if (!file_name.isEmpty()) attachPrediction(file_name);
      });

  // Help
  add("KeysAction", tr("&Keys..."))
      .key(QKeySequence(Qt::Key_F1))
      .inMenu(help)
      .describe(tr("Help -> Keys (the whole key map)"))
      .does([this] {
        auto* box = new QMessageBox(QMessageBox::NoIcon, tr("Keys"), keyMapText(),
                                    QMessageBox::Close, this);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->setModal(false);
        box->show();
      });
  add("KeyboardShortcutsAction", tr("&Keyboard shortcuts")).inMenu(help).does([this] {
    QMessageBox::information(this, tr("Keyboard shortcuts"), keyMapText());
  });
  add("AboutAction", tr("&About LPS Studio")).inMenu(help).does([this] {
    QMessageBox::about(this, tr("About LPS Studio"),
                       tr("LPS Studio %1: LiDAR panoptic segmentation viewer and labeller.")
                           .arg(QApplication::applicationVersion()));
  });
  return rows;
}

void MainWindow::createActions(const FeatureInstaller& install_features) {
  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("MainToolBar");
  actions_ = std::make_unique<ActionTable>(actionRows(), this, bar);
  for (ColourMode mode : allColourModes()) {
    mode_actions_[mode] = actions_->action(colourModeActionId(mode));
  }
  QAction* all_classes = actions_->action("PaletteAllClassesAction");
  connect(session_->palette(), &ClassPaletteDock::modeChanged, all_classes,
          [all_classes](PaletteMode mode) {
            all_classes->setChecked(mode == PaletteMode::kAllClasses);
          });

  QMenu* file = actions_->menu(tr("&File"));
  recent_menu_ = new QMenu(tr("&Recent"), file);
  recent_menu_->setObjectName("RecentMenu");
  file->insertMenu(actions_->action("SaveLabelsAction"), recent_menu_);

  QMenu* panels = editMenu()->addMenu(tr("&Panels"));
  panels->addActions({session_->palette()->toggleViewAction(),
                      session_->instancePanel()->toggleViewAction(),
                      session_->editFilters()->toggleViewAction()});

  QMenu* view = viewMenu();
  view->addSeparator();
  view->addAction(navigator_->toggleViewAction());
  view->addAction(class_panel_->toggleViewAction());

  if (install_features) install_features(*this);
  rebuildRecentMenu();
}

QMenu* MainWindow::editMenu() const { return actions_->menu(tr("&Edit")); }
QMenu* MainWindow::viewMenu() const { return actions_->menu(tr("&View")); }
QMenu* MainWindow::modelMenu() const { return actions_->menu(tr("&Model")); }

QMenu* MainWindow::addFeatureMenu(const QString& title, const QString& object_name) {
  // Help stays last: a feature's menu goes before it.
  auto* menu = new QMenu(title, menuBar());
  if (!object_name.isEmpty()) menu->setObjectName(object_name);
  menuBar()->insertMenu(actions_->menu(tr("&Help"))->menuAction(), menu);
  return menu;
}

QString MainWindow::keyMapText() const {
  QStringList text{lps::keyMapText(keyMapLines(actions_->rows()))};
  text << tr(
      "Drag with a tool: assign the palette class; Shift+drag: new instance of it;\n"
      "  Ctrl+drag: add to the active instance (last made or picked in Instances)\n"
      "Ctrl+wheel with a tool: brush radius; mouse wheel on the range image: zoom");
  // The features' keys (pre-labelling, assistance, review, problems), as their actions say.
  QStringList features;
  std::function<void(const QList<QAction*>&)> collect = [&](const QList<QAction*>& list) {
    for (QAction* action : list) {
      if (action->menu()) collect(action->menu()->actions());
      if (action->shortcut().isEmpty() || actions_->contains(action)) continue;
      const QString line =
          QString("%1: %2").arg(action->shortcut().toString(QKeySequence::PortableText),
                                action->text().remove('&').remove("..."));
      if (!features.contains(line)) features << line;
    }
  };
  collect(menuBar()->actions());
  collect(actions());
  if (!features.isEmpty()) text << tr("Features:") << features;
  return text.join('\n');
}

void MainWindow::rebuildRecentMenu() {
  if (!recent_menu_) return;
  recent_menu_->clear();
  for (const QString& path : recent_.paths()) {
    QAction* action = recent_menu_->addAction(path);
    connect(action, &QAction::triggered, this, [this, path] { openPath(path); });
  }
  recent_menu_->setEnabled(!recent_.paths().isEmpty());
}

void MainWindow::chooseBackgroundColour() {
  const QColor colour =
      QColorDialog::getColor(cloud_view_->backgroundColour(), this, tr("Background colour"));
  if (!colour.isValid()) return;
  cloud_view_->setBackgroundColour(colour);
  cloud_view_->requestRender();
}

}  // namespace lps

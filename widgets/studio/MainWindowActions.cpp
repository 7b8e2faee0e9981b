// Menus, tool bar and shortcuts of the main window.

#include <QActionGroup>
#include <QApplication>
#include <QColorDialog>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QToolBar>

#include "widgets/aggregation/AggregationMenu.h"
#include "widgets/assist/ClickSegmenting.h"
#include "widgets/assist/ClusterPicking.h"
#include "widgets/assist/GroundLabelling.h"
#include "widgets/assist/LabelCarrying.h"
#include "widgets/classes/ClassPanelDock.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/navigator/ScanNavigatorDock.h"
#ifdef LPS_WITH_INFERENCE
#include "widgets/prelabel/Prelabelling.h"
#endif
#include "widgets/review/ReviewMenu.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/studio/ErrorReporter.h"
#include "widgets/studio/MainWindow.h"
#include "widgets/studio/RangeImagePanel.h"
#include "widgets/workflow/ProblemsDock.h"
#include "widgets/workflow/ProjectReview.h"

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

}  // namespace

QString colourModeActionText(ColourMode mode, bool available) {
  const QString requirement = modeRequirement(mode);
  if (available || requirement.isEmpty()) return modeTitle(mode);
  return QObject::tr("%1 (%2)").arg(modeTitle(mode), requirement);
}

void MainWindow::createActions() {
  auto make = [this](const QString& text, const QKeySequence& key = QKeySequence()) {
    auto* action = new QAction(text, this);
    if (!key.isEmpty()) action->setShortcut(key);
    return action;
  };
  open_dataset_ = make(tr("Open &dataset..."), QKeySequence::Open);
  connect(open_dataset_, &QAction::triggered, this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Open dataset"), folderBesideDataset());
    if (!dir.isEmpty()) openPath(dir);
  });
  open_scan_ = make(tr("Open &scan..."), QKeySequence(tr("Ctrl+Shift+O")));
  connect(open_scan_, &QAction::triggered, this, [this] {
    const QString file = QFileDialog::getOpenFileName(
        this, tr("Open scan"), sequenceFolder(), tr("Point clouds (*.bin *.pcd);;All files (*)"));
    if (!file.isEmpty()) openPath(file);
  });
  save_screenshot_ = make(tr("Save screens&hot..."));
  connect(save_screenshot_, &QAction::triggered, this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Save screenshot"), "lps-studio.png",
                                                      tr("PNG (*.png)"));
    if (!file.isEmpty() && !screenshot().save(file)) {
      errors_->report(file, tr("the image could not be written"));
    }
  });
  quit_ = make(tr("&Quit"), QKeySequence::Quit);
  connect(quit_, &QAction::triggered, this, &QWidget::close);

  // Left/Right step through scans, as in point_labeler.
  previous_ = make(tr("&Previous scan"), QKeySequence(Qt::Key_Left));
  next_ = make(tr("&Next scan"), QKeySequence(Qt::Key_Right));
  connect(previous_, &QAction::triggered, this, &MainWindow::showPrevious);
  connect(next_, &QAction::triggered, this, &MainWindow::showNext);

  clear_selection_ = make(tr("Clear &selection"), QKeySequence(Qt::Key_Escape));
  connect(clear_selection_, &QAction::triggered, selection_, &ViewSelectionModel::clearSelection);
  show_all_classes_ = make(tr("Show &all classes"));
  connect(show_all_classes_, &QAction::triggered, class_panel_, &ClassPanelDock::showAll);

  mode_group_ = new QActionGroup(this);
  mode_group_->setExclusive(true);
  int key = 1;
  for (ColourMode mode : allColourModes()) {
    QAction* action =
        make(colourModeActionText(mode, false), QKeySequence(QString("Alt+%1").arg(key++)));
    action->setCheckable(true);
    action->setData(QString::fromStdString(colourModeName(mode)));
    mode_group_->addAction(action);
    connect(action, &QAction::triggered, this, [this, mode] { setColourMode(mode); });
    mode_actions_[mode] = action;
  }

  toggle_boxes_ = make(tr("Instance &boxes"), QKeySequence(tr("B")));
  toggle_boxes_->setCheckable(true);
  toggle_boxes_->setChecked(true);
  connect(toggle_boxes_, &QAction::toggled, this, [this](bool on) {
    cloud_view_->setBoxesVisible(on);
    cloud_view_->requestRender();
  });
  bigger_points_ = make(tr("Larger points"), QKeySequence(tr("+")));
  smaller_points_ = make(tr("Smaller points"), QKeySequence(tr("-")));
  connect(bigger_points_, &QAction::triggered, this, [this] {
    cloud_view_->setPointSize(cloud_view_->pointSize() + 1.0);
    cloud_view_->requestRender();
  });
  connect(smaller_points_, &QAction::triggered, this, [this] {
    cloud_view_->setPointSize(cloud_view_->pointSize() - 1.0);
    cloud_view_->requestRender();
  });
  taller_rows_ = make(tr("Taller range-image rows"), QKeySequence(tr("Ctrl+Up")));
  shorter_rows_ = make(tr("Shorter range-image rows"), QKeySequence(tr("Ctrl+Down")));
  connect(taller_rows_, &QAction::triggered, this,
          [this] { rangeView()->setRowStretch(rangeView()->rowStretch() + 1); });
  connect(shorter_rows_, &QAction::triggered, this,
          [this] { rangeView()->setRowStretch(rangeView()->rowStretch() - 1); });
  reset_range_view_ = make(tr("Reset range-image zoom"), QKeySequence(tr("Ctrl+0")));
  connect(reset_range_view_, &QAction::triggered, this, [this] { rangeView()->resetView(); });
  fit_range_width_ = make(tr("Fit range image to &width"), QKeySequence(tr("W")));
  fit_range_width_->setObjectName("FitRangeWidthAction");
  fit_range_width_->setCheckable(true);  // off: one column per screen pixel, scrolling
  connect(fit_range_width_, &QAction::toggled, this, [this](bool on) {
    rangeView()->setScaleMode(on ? RangeScale::kFitWidth : RangeScale::kWholePixels);
  });

  camera_birds_eye_ = make(tr("&Bird's-eye view"), QKeySequence(tr("F5")));
  camera_driver_ = make(tr("&Driver's view"), QKeySequence(tr("F6")));
  camera_orbit_ = make(tr("&Orbit view"), QKeySequence(tr("F7")));
  auto preset = [this](CameraPreset p) {
    cloud_view_->applyCameraPreset(p);
    cloud_view_->requestRender();
  };
  connect(camera_birds_eye_, &QAction::triggered, this,
          [preset] { preset(CameraPreset::kBirdsEye); });
  connect(camera_driver_, &QAction::triggered, this, [preset] { preset(CameraPreset::kDriver); });
  connect(camera_orbit_, &QAction::triggered, this, [preset] { preset(CameraPreset::kOrbit); });
  orbit_animation_ = make(tr("Orbit &animation"), QKeySequence(tr("F8")));
  orbit_animation_->setCheckable(true);
  connect(orbit_animation_, &QAction::toggled, cloud_view_, &PointCloudView::setOrbiting);
  background_ = make(tr("Background &colour..."));
  connect(background_, &QAction::triggered, this, &MainWindow::chooseBackgroundColour);

  pane_both_ = make(tr("Show both views"), QKeySequence(tr("Ctrl+1")));
  pane_range_ = make(tr("Maximise range image"), QKeySequence(tr("Ctrl+2")));
  pane_cloud_ = make(tr("Maximise 3D view"), QKeySequence(tr("Ctrl+3")));
  connect(pane_both_, &QAction::triggered, this, [this] { showPane(Pane::kBoth); });
  connect(pane_range_, &QAction::triggered, this, [this] { showPane(Pane::kRangeImage); });
  connect(pane_cloud_, &QAction::triggered, this, [this] { showPane(Pane::kPointCloud); });
  split_vertical_ = make(tr("Range image above 3D view"));
  split_vertical_->setCheckable(true);
  split_vertical_->setChecked(true);
  connect(split_vertical_, &QAction::toggled, this, [this](bool vertical) {
    splitter_->setOrientation(vertical ? Qt::Vertical : Qt::Horizontal);
  });

  load_prediction_ = make(tr("Load &predicted labels for this scan..."));
  connect(load_prediction_, &QAction::triggered, this, [this] {
    const QString file = QFileDialog::getOpenFileName(
        this, tr("Predicted labels"), sequenceFolder(), tr("SemanticKITTI labels (*.label)"));
    if (!file.isEmpty()) attachPrediction(file);
  });

  about_ = make(tr("&About LPS Studio"));
  connect(about_, &QAction::triggered, this, [this] {
    QMessageBox::about(this, tr("About LPS Studio"),
                       tr("LPS Studio %1: LiDAR panoptic segmentation viewer and labeller.")
                           .arg(QApplication::applicationVersion()));
  });
  shortcuts_ = make(tr("&Keyboard shortcuts"));
  connect(shortcuts_, &QAction::triggered, this,
          [this] { QMessageBox::information(this, tr("Keyboard shortcuts"), keyMapText()); });
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(open_dataset_);
  file->addAction(open_scan_);
  recent_menu_ = file->addMenu(tr("&Recent"));
  recent_menu_->setObjectName("RecentMenu");
  file->addSeparator();
  file->addAction(save_screenshot_);
  file->addSeparator();
  file->addAction(quit_);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(clear_selection_);
  edit->addAction(show_all_classes_);
  ProblemsDock::install(this, edit);  // consistency checks of the open scan, with quick fixes

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(previous_);
  view->addAction(next_);
  view->addSeparator();
  QMenu* colours = view->addMenu(tr("&Colour by"));
  for (ColourMode mode : allColourModes()) colours->addAction(mode_actions_[mode]);
  QMenu* camera = view->addMenu(tr("C&amera"));
  camera->addActions({camera_birds_eye_, camera_driver_, camera_orbit_, orbit_animation_});
  view->addActions({toggle_boxes_, bigger_points_, smaller_points_, background_});
  view->addSeparator();
  view->addActions({taller_rows_, shorter_rows_, reset_range_view_, fit_range_width_});
  view->addSeparator();
  view->addActions({pane_both_, pane_range_, pane_cloud_, split_vertical_});
  view->addSeparator();
  view->addAction(navigator_->toggleViewAction());
  view->addAction(class_panel_->toggleViewAction());
  installAggregationAction(this, view);  // the aggregated view of a window of scans

  QMenu* model = menuBar()->addMenu(tr("&Model"));
  model->addAction(load_prediction_);
  installModelWorkflowDocks(this);  // Review menu: failure review and pseudo-label curation
  ProjectReview::install(this);     // review state, scan locks: the project database
#ifdef LPS_WITH_INFERENCE
  Prelabelling::install(this, model);  // predict, show, filter and accept a model's labels
#endif

  QMenu* assist = menuBar()->addMenu(tr("A&ssist"));
  GroundLabelling::install(this, assist);  // label the scan's ground in one step
  ClusterPicking::install(this, assist);   // one click: an object cluster becomes an instance
  ClickSegmenting::install(this, assist);  // positive / negative clicks select an object
  LabelCarrying::install(this, assist);    // the previous scan's labels onto this one

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(shortcuts_);
  help->addAction(about_);
  addEditingMenus(file, edit, help);
  rebuildRecentMenu();
}

void MainWindow::createToolBar() {
  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("MainToolBar");
  bar->addAction(open_dataset_);
  bar->addAction(open_scan_);
  bar->addSeparator();
  bar->addAction(previous_);
  bar->addAction(next_);
  bar->addSeparator();
  for (ColourMode mode : allColourModes()) {
    QAction* short_action = mode_actions_[mode];
    bar->addAction(short_action);
  }
  bar->addSeparator();
  bar->addActions({camera_birds_eye_, camera_driver_, camera_orbit_, toggle_boxes_});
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

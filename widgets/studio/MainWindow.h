#pragma once
// The lps-studio main window: opens a dataset or a scan, shows the range image and the 3D view
// side by side in a splitter, linked through a ViewSelectionModel, with the scan navigator and
// the class panel as docks. It wires the pieces together; each piece lives in its own class.
// The features see it as a StudioHost (widgets/window) and are installed by whoever makes the
// window (app/studio/StudioFeatures.cpp), in the menus it offers them.

#include <QAction>
#include <QMainWindow>
#include <QStringList>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "model/schema/LabelSchema.h"
#include "model/viewing/ColourMode.h"
#include "model/viewing/EditFilters.h"
#include "model/viewing/ScanCatalogue.h"
#include "model/viewing/ScreenSelection.h"
#include "widgets/actions/ActionSpec.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/editing/EditTool.h"
#include "widgets/studio/RecentDatasets.h"
#include "widgets/window/StudioHost.h"

class QMenu;
class QSplitter;

namespace lps {

class ActionTable;
class ClassPanelDock;
class EditingSession;
class ErrorReporter;
class PointCloudView;
class RangeImagePanel;
class RangeImageView;
class ScanLoader;
class ScanNavigatorDock;
class StudioStatusBar;
class ViewSelectionModel;

// A colour mode's menu text: its name, plus what it needs while the scan lacks it.
QString colourModeActionText(ColourMode mode, bool available);

class MainWindow : public StudioHost {
  Q_OBJECT
 public:
  enum class Pane { kBoth, kRangeImage, kPointCloud };
  using EditTool = lps::EditTool;

  // Called once while the window is made, after its own menus and before the saved layout is
  // restored (so that the features' docks get their places back): installs the features.
  using FeatureInstaller = std::function<void(MainWindow& window)>;

  explicit MainWindow(LabelSchema schema, StudioOptions options = StudioOptions(),
                      const FeatureInstaller& install_features = nullptr,
                      QWidget* parent = nullptr);
  ~MainWindow() override;
  const StudioOptions& options() const override { return options_; }

  // Where the features put their actions: the window's Edit, View and Model menus, and menus of
  // their own (before Help).
  QMenu* editMenu() const;
  QMenu* viewMenu() const;
  QMenu* modelMenu() const;
  QMenu* addFeatureMenu(const QString& title, const QString& object_name = QString());

  // A dataset folder or one scan file, showing scan `first_scan` (0 when out of range). False
  // (and the error reported) when it cannot be opened.
  bool openPath(const QString& path, int first_scan = 0) override;
  // Start-up without a path: the dataset and scan of the last session (QSettings "lastPath",
  // "lastScan"). False when there is none or it cannot be opened.
  bool reopenLastScan();
  // The open dataset's folder (a single scan's folder), empty when none: where file dialogs
  // start.
  QString datasetFolder() const override;
  // The folder that holds the open dataset: where output datasets (Save to dataset, Export)
  // usually go, and other datasets are opened from. Empty when none is open.
  QString folderBesideDataset() const;
  // The sequence folder of the scan on screen (DATASET/sequences/NN), where predictions of it
  // usually sit; the dataset folder when none is shown.
  QString sequenceFolder() const;
  // Scans other than the one on screen whose autosave journal waits (named in the status bar).
  QStringList scansWithJournals() const;
  void showScan(int index) override;
  void showNext();
  void showPrevious();
  int currentIndex() const override { return current_index_; }
  const ViewedScanPtr& currentScan() const override { return current_; }
  const ScanCatalogue* catalogue() const override { return catalogue_ ? &*catalogue_ : nullptr; }

  // The one place the colour mode is set: the views' colours, the legend and the Colour-by
  // actions (tool bar and menu) follow; colourModeChosen tells the others (the review dock).
  // An unavailable mode is refused.
  void setColourMode(ColourMode mode) override;
  ColourMode colourMode() const override { return mode_; }
  bool isColourModeEnabled(ColourMode mode) const;
  // Reads a .label file as the network's prediction for the current scan (error mode needs it).
  bool attachPrediction(const QString& label_path);
  // A network's output for scan `index` (pre-labelling, widgets/prelabel), kept with the scan so
  // that the error and confidence modes use it (`confidence` may be empty). False unless `index`
  // is on screen and the sizes fit.
  bool attachPrediction(int index, PanopticLabels labels, std::vector<float> confidence) override;
  // Scan `index` was predicted (shown or not): the navigator marks it.
  void markPredicted(int index) override;
  // Pre-labelling display: colour the label modes by `labels` instead of the document's (null:
  // the document's) and hide the points whose flag in `mask` is 0, on top of the edit filters
  // (empty: none). Reset whenever another scan is shown.
  void setDisplayOverride(std::shared_ptr<const PanopticLabels> labels,
                          std::vector<uint8_t> mask) override;
  // The failure review's error map of scan `index` (null: none), which makes the Review colour
  // mode available; while that mode is on the views show it. False unless `index` is on screen
  // and the sizes fit.
  bool attachReviewErrors(int index, std::shared_ptr<const PointErrorMap> map) override;

  void showPane(Pane pane);
  // The window as it looks, the 3D view's GL content included.
  QImage screenshot() override;

  RangeImageView* rangeView() const override;
  PointCloudView* cloudView() const override { return cloud_view_; }
  ViewSelectionModel* selection() const override { return selection_; }
  ClassPanelDock* classPanel() const override { return class_panel_; }
  ScanNavigatorDock* navigator() const override { return navigator_; }
  ScanLoader* loader() const override { return loader_; }
  ErrorReporter* errors() const override { return errors_; }
  StudioStatusBar* studioStatusBar() const override { return status_; }
  const LabelSchema& schema() const override { return schema_; }

  // --- editing: the session holds the tools, the docks, saving and export ---------------------
  EditingSession* session() const override { return session_; }
  AnnotationController* editing() const override;  // the session's controller
  // The key map of the action table (F1), the mouse and the features' keys.
  QString keyMapText() const;
  // Every action of the window with its keys, menu and key-map words (MainWindowActions.cpp).
  const ActionTable& actionTable() const override { return *actions_; }
  QAction* undoAction() const override;
  QAction* redoAction() const override;
  QAction* clearSelectionAction() const override;  // Esc

  // StudioHost: for the editing session and the features.
  void replaceCurrentScan(ViewedScanPtr scan) override;
  // The navigator is redrawn only when the marks change.
  void changeScanState(int index, const std::function<void(ScanState&)>& change) override;
  void recolour() override;

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  // MainWindowActions.cpp
  ActionTableRows actionRows();
  // The table's actions, menus and tool bar, then the features'.
  void createActions(const FeatureInstaller& install_features);
  void rebuildRecentMenu();
  void chooseBackgroundColour();
  // MainWindow.cpp
  void onScanReady(int index, ViewedScanPtr scan);
  void onLoadFailed(int index, const QString& file, const QString& message);
  void updateModeActions();
  QString describePoint(int32_t point) const;
  QString hiddenText(int32_t point) const;  // why the point is not drawn; empty when it is
  QString selectionText() const;            // the selected points; empty without any
  void updateCursorInfo();
  void updateSelectionMarks();
  void restoreSettings();
  void saveSettings();
  // MainWindowColours.cpp: the edited points' new colours
  void onLabelsChanged(const std::vector<uint32_t>& points);

  LabelSchema schema_;
  StudioOptions options_;
  std::optional<ScanCatalogue> catalogue_;
  ViewedScanPtr current_;
  int current_index_ = -1;
  ColourMode mode_ = ColourMode::kSemantic;
  ColouringOptions colouring_;
  RecentDatasets recent_;
  std::vector<std::size_t> journal_scans_;  // found when the dataset opened

  QSplitter* splitter_ = nullptr;
  RangeImagePanel* range_panel_ = nullptr;
  PointCloudView* cloud_view_ = nullptr;
  ScanNavigatorDock* navigator_ = nullptr;
  ClassPanelDock* class_panel_ = nullptr;
  StudioStatusBar* status_ = nullptr;
  ViewSelectionModel* selection_ = nullptr;
  ScanLoader* loader_ = nullptr;
  ErrorReporter* errors_ = nullptr;

  std::unique_ptr<ActionTable> actions_;
  std::map<ColourMode, QAction*> mode_actions_;  // of actions_
  QMenu* recent_menu_ = nullptr;

  EditingSession* session_ = nullptr;
  std::vector<Rgb> point_colours_;  // what the views were drawn with, patched per edit
  std::shared_ptr<const PanopticLabels> display_labels_;  // setDisplayOverride
  std::vector<uint8_t> display_mask_;
  std::vector<uint8_t> editable_;
};

}  // namespace lps

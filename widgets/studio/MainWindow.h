#pragma once
// The lps-studio main window: opens a dataset or a scan, shows the range image and the 3D view
// side by side in a splitter, linked through a ViewSelectionModel, with the scan navigator and
// the class panel as docks. It wires the pieces together; each piece lives in its own class.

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

struct StudioOptions {
  bool use_settings = true;   // restore and save window state and recent datasets
  bool error_dialogs = true;  // tests switch the dialogs off and watch errorOccurred
  std::size_t cache_capacity = 8;
  // Answers for the editing prompts, so that tests and scripts never block on a dialog:
  // unsaved changes ("save", "discard", "cancel"; empty = ask) and a found autosave journal
  // ("recover", "discard"; empty = ask). Without error dialogs an empty answer keeps everything
  // as it is (cancel the switch, leave the journal), so nothing blocks and nothing is lost.
  QString unsaved_answer;
  QString recovery_answer;
  // A save finds the label file changed on disk since it was read (another window or program
  // wrote it): "theirs" (reload it, dropping the edits), "overwrite", "copy" (save the edits
  // beside it as NNNNNN.mine.label), "cancel"; empty = ask (without dialogs: cancel).
  QString disk_change_answer;
  StudioOptions& diskChangeAnswer(const QString& v) {
    disk_change_answer = v;
    return *this;
  }
  EditingOptions editing;
  StudioOptions& unsavedAnswer(const QString& v) {
    unsaved_answer = v;
    return *this;
  }
  StudioOptions& recoveryAnswer(const QString& v) {
    recovery_answer = v;
    return *this;
  }
  StudioOptions& editingOptions(const EditingOptions& v) {
    editing = v;
    return *this;
  }
  StudioOptions& useSettings(bool v) {
    use_settings = v;
    return *this;
  }
  StudioOptions& errorDialogs(bool v) {
    error_dialogs = v;
    return *this;
  }
  StudioOptions& cacheCapacity(std::size_t v) {
    cache_capacity = v;
    return *this;
  }
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  enum class Pane { kBoth, kRangeImage, kPointCloud };
  using EditTool = lps::EditTool;

  explicit MainWindow(LabelSchema schema, StudioOptions options = StudioOptions(),
                      QWidget* parent = nullptr);
  ~MainWindow() override;
  const StudioOptions& options() const { return options_; }

  // A dataset folder or one scan file, showing scan `first_scan` (0 when out of range). False
  // (and the error reported) when it cannot be opened.
  bool openPath(const QString& path, int first_scan = 0);
  // Start-up without a path: the dataset and scan of the last session (QSettings "lastPath",
  // "lastScan"). False when there is none or it cannot be opened.
  bool reopenLastScan();
  // The open dataset's folder (a single scan's folder), empty when none: where file dialogs
  // start.
  QString datasetFolder() const;
  // The folder that holds the open dataset: where output datasets (Save to dataset, Export)
  // usually go, and other datasets are opened from. Empty when none is open.
  QString folderBesideDataset() const;
  // The sequence folder of the scan on screen (DATASET/sequences/NN), where predictions of it
  // usually sit; the dataset folder when none is shown.
  QString sequenceFolder() const;
  // Scans other than the one on screen whose autosave journal waits (named in the status bar).
  QStringList scansWithJournals() const;
  void showScan(int index);
  void showNext();
  void showPrevious();
  int currentIndex() const { return current_index_; }
  const ViewedScanPtr& currentScan() const { return current_; }
  const ScanCatalogue* catalogue() const { return catalogue_ ? &*catalogue_ : nullptr; }

  // The one place the colour mode is set: the views' colours, the legend and the Colour-by
  // actions (tool bar and menu) follow; colourModeChosen tells the others (the review dock).
  // An unavailable mode is refused.
  void setColourMode(ColourMode mode);
  ColourMode colourMode() const { return mode_; }
  bool isColourModeEnabled(ColourMode mode) const;
  // Reads a .label file as the network's prediction for the current scan (error mode needs it).
  bool attachPrediction(const QString& label_path);
  // A network's output for scan `index` (pre-labelling, widgets/prelabel), kept with the scan so
  // that the error and confidence modes use it (`confidence` may be empty). False unless `index`
  // is on screen and the sizes fit.
  bool attachPrediction(int index, PanopticLabels labels, std::vector<float> confidence);
  // Scan `index` was predicted (shown or not): the navigator marks it.
  void markPredicted(int index);
  // Pre-labelling display: colour the label modes by `labels` instead of the document's (null:
  // the document's) and hide the points whose flag in `mask` is 0, on top of the edit filters
  // (empty: none). Reset whenever another scan is shown.
  void setDisplayOverride(std::shared_ptr<const PanopticLabels> labels, std::vector<uint8_t> mask);
  // The failure review's error map of scan `index` (null: none), which makes the Review colour
  // mode available; while that mode is on the views show it. False unless `index` is on screen
  // and the sizes fit.
  bool attachReviewErrors(int index, std::shared_ptr<const PointErrorMap> map);

  void showPane(Pane pane);
  // The window as it looks, the 3D view's GL content included.
  QImage screenshot();

  RangeImageView* rangeView() const;
  PointCloudView* cloudView() const { return cloud_view_; }
  ViewSelectionModel* selection() const { return selection_; }
  ClassPanelDock* classPanel() const { return class_panel_; }
  ScanNavigatorDock* navigator() const { return navigator_; }
  ScanLoader* loader() const { return loader_; }
  ErrorReporter* errors() const { return errors_; }
  StudioStatusBar* studioStatusBar() const { return status_; }
  const LabelSchema& schema() const { return schema_; }

  // --- editing: the session holds the tools, the docks, saving and export ---------------------
  EditingSession* session() const { return session_; }
  AnnotationController* editing() const;  // the session's controller
  // The key map of the action table (F1), the mouse and the features' keys.
  QString keyMapText() const;
  // Every action of the window with its keys, menu and key-map words (MainWindowActions.cpp).
  const ActionTable& actionTable() const { return *actions_; }
  QAction* undoAction() const;
  QAction* redoAction() const;
  QAction* clearSelectionAction() const;  // Esc

  // For the editing session (widgets/editing/EditingSession): the scan on screen with other
  // data (labels, a prediction): into the cache, the selection (hover and selection stay) and
  // the colour-mode actions.
  void replaceCurrentScan(ViewedScanPtr scan);
  // One scan's marks in the catalogue and the navigator (the navigator only when they change).
  void changeScanState(int index, const std::function<void(ScanState&)>& change);
  // The views' colours and visible points from the scan, its document and the filters.
  void recolour();

 signals:
  // Scan `index` is the current one and its document is about to open (a lock decides here
  // whether it opens read-only, before a journal recovery is offered).
  void scanOpening(int index);
  void scanShown(int index);
  // setColourMode was called (by a Colour-by action or by code); not sent when a scan without
  // the data of the mode falls back to another.
  void colourModeChosen(ColourMode mode);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  // MainWindowActions.cpp
  ActionTableRows actionRows();
  // The table's actions, menus and tool bar, and the features' menus.
  void createActions();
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

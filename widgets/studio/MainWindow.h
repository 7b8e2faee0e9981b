#pragma once
// The lps-studio main window: opens a dataset or a scan, shows the range image and the 3D view
// side by side in a splitter, linked through a ViewSelectionModel, with the scan navigator and
// the class panel as docks. It wires the pieces together; each piece lives in its own class.

#include <QAction>
#include <QMainWindow>
#include <map>
#include <memory>
#include <optional>

#include "model/schema/LabelSchema.h"
#include "model/viewing/ColourMode.h"
#include "model/viewing/ScanCatalogue.h"
#include "widgets/studio/RecentDatasets.h"

class QActionGroup;
class QMenu;
class QSplitter;

namespace lps {

class ClassPanelDock;
class ErrorReporter;
class PointCloudView;
class RangeImagePanel;
class RangeImageView;
class ScanLoader;
class ScanNavigatorDock;
class StudioStatusBar;
class ViewSelectionModel;

struct StudioOptions {
  bool use_settings = true;   // restore and save window state and recent datasets
  bool error_dialogs = true;  // tests switch the dialogs off and watch errorOccurred
  std::size_t cache_capacity = 8;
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

  explicit MainWindow(LabelSchema schema, StudioOptions options = StudioOptions(),
                      QWidget* parent = nullptr);
  ~MainWindow() override;

  // A dataset folder or one scan file. False (and the error reported) when it cannot be opened.
  bool openPath(const QString& path);
  void showScan(int index);
  void showNext();
  void showPrevious();
  int currentIndex() const { return current_index_; }
  const ViewedScanPtr& currentScan() const { return current_; }
  const ScanCatalogue* catalogue() const { return catalogue_ ? &*catalogue_ : nullptr; }

  void setColourMode(ColourMode mode);
  ColourMode colourMode() const { return mode_; }
  bool isColourModeEnabled(ColourMode mode) const;
  // Reads a .label file as the network's prediction for the current scan (error mode needs it).
  bool attachPrediction(const QString& label_path);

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

 signals:
  void scanShown(int index);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  // MainWindowActions.cpp
  void createActions();
  void createMenus();
  void createToolBar();
  void rebuildRecentMenu();
  void chooseBackgroundColour();
  // MainWindow.cpp
  void onScanReady(int index, ViewedScanPtr scan);
  void onLoadFailed(int index, const QString& file, const QString& message);
  void recolour();
  void updateModeActions();
  QString describePoint(int32_t point) const;
  void updateCursorInfo();
  void updateSelectionMarks();
  void restoreSettings();
  void saveSettings();

  LabelSchema schema_;
  StudioOptions options_;
  std::optional<ScanCatalogue> catalogue_;
  ViewedScanPtr current_;
  int current_index_ = -1;
  ColourMode mode_ = ColourMode::kSemantic;
  ColouringOptions colouring_;
  RecentDatasets recent_;

  QSplitter* splitter_ = nullptr;
  RangeImagePanel* range_panel_ = nullptr;
  PointCloudView* cloud_view_ = nullptr;
  ScanNavigatorDock* navigator_ = nullptr;
  ClassPanelDock* class_panel_ = nullptr;
  StudioStatusBar* status_ = nullptr;
  ViewSelectionModel* selection_ = nullptr;
  ScanLoader* loader_ = nullptr;
  ErrorReporter* errors_ = nullptr;

  std::map<ColourMode, QAction*> mode_actions_;
  QActionGroup* mode_group_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QAction* open_dataset_ = nullptr;
  QAction* open_scan_ = nullptr;
  QAction* save_screenshot_ = nullptr;
  QAction* quit_ = nullptr;
  QAction* previous_ = nullptr;
  QAction* next_ = nullptr;
  QAction* clear_selection_ = nullptr;
  QAction* show_all_classes_ = nullptr;
  QAction* toggle_boxes_ = nullptr;
  QAction* bigger_points_ = nullptr;
  QAction* smaller_points_ = nullptr;
  QAction* taller_rows_ = nullptr;
  QAction* shorter_rows_ = nullptr;
  QAction* reset_range_view_ = nullptr;
  QAction* camera_birds_eye_ = nullptr;
  QAction* camera_driver_ = nullptr;
  QAction* camera_orbit_ = nullptr;
  QAction* orbit_animation_ = nullptr;
  QAction* background_ = nullptr;
  QAction* pane_both_ = nullptr;
  QAction* pane_range_ = nullptr;
  QAction* pane_cloud_ = nullptr;
  QAction* split_vertical_ = nullptr;
  QAction* load_prediction_ = nullptr;
  QAction* about_ = nullptr;
  QAction* shortcuts_ = nullptr;
};

}  // namespace lps

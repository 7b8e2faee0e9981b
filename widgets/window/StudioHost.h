#pragma once
// What the features of lps-studio (editing, pre-labelling, review, curation, aggregation,
// assistance, the project database) see of the main window: the scan on screen and its
// catalogue, the views and docks they work with, the few things they ask the window to do, and
// its signals. They are given a StudioHost and never include the window (widgets/studio), which
// implements it; app/studio installs them.

#include <QImage>
#include <QMainWindow>
#include <QString>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "model/viewing/ColourMode.h"
#include "model/viewing/ScanCatalogue.h"
#include "model/viewing/ViewedScan.h"
#include "widgets/window/StudioOptions.h"

class QAction;

namespace lps {

class ActionTable;
class AnnotationController;
class ClassPanelDock;
class EditingSession;
class ErrorReporter;
class LabelSchema;
class PointCloudView;
class RangeImageView;
class ScanLoader;
class ScanNavigatorDock;
class StudioStatusBar;
class ViewSelectionModel;

class StudioHost : public QMainWindow {
  Q_OBJECT
 public:
  using QMainWindow::QMainWindow;
  ~StudioHost() override = default;

  virtual const StudioOptions& options() const = 0;
  virtual const LabelSchema& schema() const = 0;

  // --- the dataset and the scan on screen ------------------------------------------------------
  virtual const ScanCatalogue* catalogue() const = 0;  // null while none is open
  virtual int currentIndex() const = 0;
  virtual const ViewedScanPtr& currentScan() const = 0;
  // The open dataset's folder (a single scan's folder), empty when none.
  virtual QString datasetFolder() const = 0;
  // A dataset folder or one scan file, showing scan `first_scan`; false (reported) on failure.
  virtual bool openPath(const QString& path, int first_scan = 0) = 0;
  virtual void showScan(int index) = 0;
  // The scan on screen with other data (labels, a prediction): into the cache, the selection
  // (hover and selection stay) and the colour-mode actions.
  virtual void replaceCurrentScan(ViewedScanPtr scan) = 0;
  // One scan's marks in the catalogue and the navigator.
  virtual void changeScanState(int index, const std::function<void(ScanState&)>& change) = 0;
  // The views' colours and visible points from the scan, its document and the filters.
  virtual void recolour() = 0;

  // --- what the models add to the scan on screen (false unless `index` is on screen and the
  // sizes fit) ----------------------------------------------------------------------------------
  virtual bool attachPrediction(int index, PanopticLabels labels,
                                std::vector<float> confidence) = 0;
  virtual void markPredicted(int index) = 0;  // the navigator marks the scan
  // Colour the label modes by `labels` (null: the document's) and hide the points whose flag in
  // `mask` is 0 (empty: none), until another scan is shown.
  virtual void setDisplayOverride(std::shared_ptr<const PanopticLabels> labels,
                                  std::vector<uint8_t> mask) = 0;
  // The failure review's error map (null: none): makes the Review colour mode available.
  virtual bool attachReviewErrors(int index, std::shared_ptr<const PointErrorMap> map) = 0;
  // The one place the colour mode is set; an unavailable mode is refused.
  virtual void setColourMode(ColourMode mode) = 0;
  virtual ColourMode colourMode() const = 0;
  virtual QImage screenshot() = 0;  // the window as it looks, the 3D view included

  // --- the window's pieces --------------------------------------------------------------------
  virtual PointCloudView* cloudView() const = 0;
  virtual RangeImageView* rangeView() const = 0;
  virtual ViewSelectionModel* selection() const = 0;
  virtual ClassPanelDock* classPanel() const = 0;
  virtual ScanNavigatorDock* navigator() const = 0;
  virtual ScanLoader* loader() const = 0;
  virtual ErrorReporter* errors() const = 0;
  virtual StudioStatusBar* studioStatusBar() const = 0;
  virtual EditingSession* session() const = 0;
  virtual AnnotationController* editing() const = 0;  // the session's controller
  // The window's own actions (its menus, tool bar and key map).
  virtual const ActionTable& actionTable() const = 0;
  virtual QAction* undoAction() const = 0;
  virtual QAction* redoAction() const = 0;
  virtual QAction* clearSelectionAction() const = 0;  // Esc

 signals:
  // Scan `index` is the current one and its document is about to open (a lock decides here
  // whether it opens read-only, before a journal recovery is offered).
  void scanOpening(int index);
  void scanShown(int index);
  // setColourMode was called (by a Colour-by action or by code); not sent when a scan without
  // the data of the mode falls back to another.
  void colourModeChosen(ColourMode mode);
};

}  // namespace lps

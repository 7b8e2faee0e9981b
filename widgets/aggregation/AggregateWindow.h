#pragma once
// The aggregated view: a window of a sequence's scans registered into one 3D view (display
// subset by voxels, see VoxelDisplaySubset.h), coloured by scan, class or instance. Brush, lasso
// and box strokes (the 3D view's tools) select drawn points through all depths; the selection
// expands to every original point of the selected voxels, and the edit (assign the chosen
// class, or with Shift a new instance with a sequence-wide id) is one undo step over all
// affected scans. "Visible points only" (V, on by default as in the main window) keeps a stroke
// to the points not hidden behind others; while a stroke is held the status bar says how many
// points of how many scans it will change. The class list is the main palette's, with its keys,
// and starts on the class the main palette has. A click in Navigate mode picks an instance for
// "propagate class" and "instance moving".
// With a registry the scans' documents are shared with the main window (an edit here is at once
// an edit there; see model/annotation/AnnotationRegistry.h for undo across windows).
// Saving writes each edited scan's .label atomically, never over a file that changed on disk
// since it was read. Loading runs off the UI thread. Esc and Ctrl+W close the window.
// Scan locks (model/workflow/HeldScanLocks.h): with a project database beside the dataset the
// window takes the lock of every scan it loads, under the main window's identity and counts when
// it shares them, beats their heartbeats while open and gives them back on closing. A scan
// another process holds stays read-only here: strokes and tools skip its points, a banner names
// it and its holder, and Save never writes it. While the window is open each heartbeat also asks
// whether such a scan is free now (its holder let go or went silent) and the banner says so; its
// "Try again" takes the locks it can get, and a scan taken without edits here reloads the labels
// its holder saved meanwhile.

#include <QComboBox>
#include <QFutureWatcher>
#include <QLabel>
#include <QMainWindow>
#include <QStringList>
#include <QTimer>
#include <memory>
#include <string>
#include <vector>

#include "model/aggregation/AggregateAnnotation.h"
#include "model/aggregation/AggregateDisplay.h"
#include "model/aggregation/SequenceAggregate.h"
#include "model/aggregation/VoxelDisplaySubset.h"
#include "model/core/ChainedSetter.h"
#include "model/schema/LabelSchema.h"
#include "model/viewing/ScreenSelection.h"
#include "model/workflow/HeldScanLocks.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/AnnotationController.h"

class QAction;
class QToolBar;

namespace lps {

struct AggregateWindowOptions {
  VoxelDisplayOptions display;
  // Answer to "save changes?" on close ("save", "discard", "cancel"; empty = ask). Discard
  // undoes this window's edits (the documents may be shared).
  QString unsaved_answer;
  // Answer to "label files changed on disk since they were read" at a save ("theirs": reload
  // those files, dropping this window's edits of them (one undo step), "overwrite", "copy":
  // write NNNNNN.mine.label beside them, "cancel": leave them unsaved; empty = ask). The other
  // edited scans are saved whatever the answer.
  QString disk_change_answer;
  LPS_SETTER(diskChangeAnswer, disk_change_answer)
  // Documents shared with other windows; null: this window's own.
  std::shared_ptr<AnnotationRegistry> registry;
  // The class strokes start with (the main palette's); 0 = the first class of the palette.
  uint32_t start_class = 0;
  // The locks of this process (the main window's ProjectReview::scanLocks); null: the window
  // opens the dataset's project database itself when there is one.
  std::shared_ptr<HeldScanLocks> locks;
  LPS_SETTER(scanLocks, locks)
  LPS_SETTER(registryToShare, registry)
  LPS_SETTER(startClass, start_class)
  LPS_SETTER(displayOptions, display)
  LPS_SETTER(unsavedAnswer, unsaved_answer)
};

// The scans [first, last] of a sequence, `size` scans starting at `index` where the sequence
// allows (moved back at its end).
struct ScanRange {
  std::size_t first = 0;
  std::size_t last = 0;
};
ScanRange windowStartingAt(std::size_t index, std::size_t size, std::size_t scan_count);

class AggregateWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit AggregateWindow(LabelSchema schema, AggregateWindowOptions options = {},
                           QWidget* parent = nullptr);
  ~AggregateWindow() override;

  // Starts loading in the background; `loaded` reports the outcome.
  void openWindow(const QString& dataset_root, const QString& sequence, std::size_t first,
                  std::size_t last);
  bool isLoading() const { return watcher_.isRunning(); }
  bool hasAggregate() const { return annotation_ != nullptr; }

  PointCloudView* view() const { return view_; }
  const SequenceAggregate* aggregate() const { return aggregate_.get(); }
  const AggregateAnnotation* annotation() const { return annotation_.get(); }
  const VoxelDisplaySubset& displaySubset() const { return subset_; }

  // The 3D view's left-button tool. While a stroke tool is on, the camera ignores the mouse, so
  // that drawing a box does not also turn the view under it.
  void setTool(CloudTool tool);
  void setCurrentClass(uint32_t raw);
  uint32_t currentClass() const;
  void setVisibleOnly(bool on);
  bool visibleOnly() const { return visible_only_; }
  // The stroke being drawn: how many original points of how many scans it would change.
  struct StrokePreview {
    std::size_t points = 0;
    std::size_t scans = 0;
  };
  StrokePreview preview(const std::vector<uint32_t>& display_points) const;
  QString statusText() const;
  void setColouring(AggregateColouring colouring);
  AggregateColouring colouring() const { return colouring_; }

  // Edits the original points of the voxels of these drawn points (indices into the display
  // subset). kExtendInstance is not offered across scans and assigns the class instead.
  Status applyToDisplayPoints(const std::vector<uint32_t>& display_points, StrokeMode mode);
  // Drawn points inside a widget-coordinate box (visible ones only when visibleOnly()).
  std::vector<uint32_t> displayPointsInBox(const QRectF& box) const;
  // The instance of a drawn point (a click in Navigate mode): its sequence id, 0 for none.
  uint32_t pickInstance(uint32_t display_point);
  uint32_t pickedInstance() const { return picked_instance_; }
  // The chosen class to every scan's points of the picked instance (propagateInstanceClass).
  Status propagateClassToPickedInstance();
  // The picked instance's points become moving (or static) in every scan of the window.
  Status markPickedInstanceMoving(bool moving);
  Status undo();
  Status redo();
  // Writes every edited scan it may write. Label files changed on disk since they were read
  // are reloaded (keep theirs), replaced, copied beside or left as the user answers (never
  // silently overwritten).
  Result<std::size_t> save();
  Result<std::size_t> linkInstances();
  QAction* closeAction() const { return close_; }  // Ctrl+W, Esc
  QLabel* statusLabel() const { return status_; }
  // The read-only banner's text (which scans another process holds, and who); empty when none.
  QString readOnlyText() const;
  // "NN/NNNNNN" of the scans whose locks this window holds.
  std::vector<std::string> lockedScans() const;
  // "Try again" on the banner: asks again for the lock of every read-only scan; a scan taken
  // becomes editable and, when it has no edits here, reloads its label file if that changed.
  // Returns how many scans became editable.
  std::size_t retryLocks();
  QAction* retryLocksAction() const { return retry_; }
  // How often locks are beaten and read-only scans asked after (default kDefaultHeartbeatMs).
  void setHeartbeatIntervalMs(int ms);

 signals:
  void loaded(bool ok, QString message);
  void toolChanged(CloudTool tool);
  void edited();
  // After a save: the label files written (each scan's .label path).
  void labelFilesSaved(QStringList label_paths);
  // Scans whose labels were reloaded from their label files (keep theirs, a lock taken again):
  // the documents hold the files' labels now.
  void labelFilesReloaded(QStringList label_paths);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  struct Loaded;
  void createActions();
  void onLoaded();
  void recolour();
  Status moveInHistory(bool forward);  // redo when forward, else undo
  void report(const Status& status, const QString& done);
  void updateActions();
  std::vector<uint32_t> displayPointsInPolygon(std::vector<float> xs, std::vector<float> ys) const;
  void connectBrush();
  void connectShapes();
  void createClassActions(QToolBar* bar);
  // Points the tools may take now: depth-visible ones when visibleOnly(), else all (empty).
  std::vector<uint8_t> eligible(const ScreenProjection& projection) const;
  void showPreview(const std::vector<uint32_t>& display_points);
  // Another window changed a shared document of this window: recolour soon.
  void onSharedChange(const std::string& label_path);
  // Recolours and refreshes the actions after a model change; `status` passes through.
  Status afterEdit(Status status);
  // Takes the lock of every scan of the loaded window; scans held elsewhere become read-only.
  // Returns what the user should know (takeovers, a database error), empty when nothing.
  QString lockScans();
  // Asks for the lock of window scan `s`: held, or read-only naming the holder. Returns what the
  // user should know (a takeover, a database error), empty when nothing.
  QString lockScan(std::size_t s);
  void heartbeatLocks();
  // The scans reloaded (AggregateAnnotation::keepLabelsOnDisk): recoloured, and the main window
  // told. Returns the error of the scans that could not be.
  Status reloadFromDisk(const std::vector<std::size_t>& scans);
  void releaseLocks();
  void showReadOnlyBanner();
  // "theirs", "overwrite", "copy" or "cancel" for these changed label files.
  QString askAboutDiskChanges(const std::vector<std::size_t>& scans);

  LabelSchema schema_;
  AggregateWindowOptions options_;
  PointCloudView* view_ = nullptr;
  QComboBox* class_box_ = nullptr;
  QComboBox* colouring_box_ = nullptr;
  QLabel* status_ = nullptr;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  QAction* save_ = nullptr;
  QAction* link_ = nullptr;
  QAction* mark_moving_ = nullptr;
  QAction* propagate_ = nullptr;
  QAction* instance_moving_ = nullptr;
  QAction* brush_ = nullptr;
  QAction* navigate_ = nullptr;
  QAction* lasso_ = nullptr;
  QAction* box_ = nullptr;
  QAction* visible_only_action_ = nullptr;
  QAction* close_ = nullptr;
  QToolBar* instance_bar_ = nullptr;
  bool visible_only_ = true;
  // Box and lasso: the projection and eligible points of the shape being drawn.
  ScreenProjection shape_projection_;
  std::vector<uint8_t> shape_eligible_;
  bool shape_active_ = false;
  std::vector<uint8_t> stroke_eligible_;
  int registry_listener_ = 0;
  QTimer* shared_recolour_ = nullptr;
  QString dataset_root_;
  std::shared_ptr<HeldScanLocks> locks_;
  std::vector<std::string> scan_names_;  // per window scan, "NN/NNNNNN"
  std::vector<bool> holds_lock_;         // per window scan
  std::vector<bool> lock_free_;          // per window scan: read-only, but nobody holds it now
  QTimer* heartbeat_ = nullptr;
  QToolBar* banner_ = nullptr;
  QLabel* banner_label_ = nullptr;
  QAction* retry_ = nullptr;

  QFutureWatcher<std::shared_ptr<Loaded>> watcher_;
  std::unique_ptr<SequenceAggregate> aggregate_;
  std::unique_ptr<AggregateAnnotation> annotation_;
  VoxelDisplaySubset subset_;
  AggregateColouring colouring_ = AggregateColouring::kScan;
  std::vector<uint32_t> last_selection_;  // original points of the last stroke, for "mark moving"
  uint32_t picked_instance_ = 0;
  // A brush stroke collects the drawn points under the path of its samples and edits once, on
  // release.
  ScreenProjection stroke_projection_;
  std::vector<uint32_t> stroke_points_;
  QPointF last_brush_pos_;  // the stroke's previous sample (widget coordinates)
  StrokeMode stroke_mode_ = StrokeMode::kAssignClass;
  float brush_radius_ = 20.f;  // widget pixels
};

}  // namespace lps

#pragma once
// The aggregated view: a window of a sequence's scans registered into one 3D view (display
// subset by voxels, see VoxelDisplaySubset.h), coloured by scan, class or instance. Brush, lasso
// and box strokes (the 3D view's tools) select drawn points through all depths; the selection
// expands to every original point of the selected voxels, and the edit (assign the chosen
// class, or with Shift a new instance with a sequence-wide id) is one undo step over all
// affected scans. A click in Navigate mode picks an instance for "propagate class" and
// "instance moving".
// Saving writes each edited scan's .label atomically. Loading runs off the UI thread.

#include <QComboBox>
#include <QFutureWatcher>
#include <QLabel>
#include <QMainWindow>
#include <QStringList>
#include <memory>
#include <string>
#include <vector>

#include "model/aggregation/AggregateAnnotation.h"
#include "model/aggregation/AggregateDisplay.h"
#include "model/aggregation/SequenceAggregate.h"
#include "model/aggregation/VoxelDisplaySubset.h"
#include "model/schema/LabelSchema.h"
#include "model/viewing/ScreenSelection.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/AnnotationController.h"

class QAction;

namespace lps {

struct AggregateWindowOptions {
  VoxelDisplayOptions display;
  // Answer to "save changes?" on close ("save", "discard", "cancel"; empty = ask).
  QString unsaved_answer;
  AggregateWindowOptions& displayOptions(const VoxelDisplayOptions& v) {
    display = v;
    return *this;
  }
  AggregateWindowOptions& unsavedAnswer(const QString& v) {
    unsaved_answer = v;
    return *this;
  }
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
  void setColouring(AggregateColouring colouring);
  AggregateColouring colouring() const { return colouring_; }

  // Edits the original points of the voxels of these drawn points (indices into the display
  // subset). kExtendInstance is not offered across scans and assigns the class instead.
  Status applyToDisplayPoints(const std::vector<uint32_t>& display_points, StrokeMode mode);
  // Drawn points inside a widget-coordinate box, through all depths.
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
  Result<std::size_t> save();
  Result<std::size_t> linkInstances();

 signals:
  void loaded(bool ok, QString message);
  void edited();
  // After a save: the label files written (each scan's .label path).
  void labelFilesSaved(QStringList label_paths);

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
  // Recolours and refreshes the actions after a model change; `status` passes through.
  Status afterEdit(Status status);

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

#include "widgets/aggregation/AggregateWindow.h"

#include <QVTKInteractor.h>

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>
#include <QtConcurrent>
#include <algorithm>
#include <filesystem>
#include <set>

#include "model/viewing/DrawnShape.h"
#include "model/viewing/ScreenSelection.h"
#include "model/viewing/ViewedScan.h"
#include "model/workflow/DatasetConsistency.h"
#include "widgets/aggregation/AggregateClickSegmenting.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/DiskChangeQuestion.h"
#include "widgets/editing/PaletteKeys.h"

namespace lps {

ScanRange windowStartingAt(std::size_t index, std::size_t size, std::size_t scan_count) {
  if (scan_count == 0) return {};
  size = std::clamp<std::size_t>(size, 1, scan_count);
  const std::size_t first = std::min(index, scan_count - size);
  return {first, first + size - 1};
}

// Everything the worker thread makes; the window takes it over on the UI thread.
struct AggregateWindow::Loaded {
  std::unique_ptr<SequenceAggregate> aggregate;
  std::unique_ptr<AggregateAnnotation> annotation;
  VoxelDisplaySubset subset;
  ViewedScanPtr display;
  QString error;
};

AggregateWindow::AggregateWindow(LabelSchema schema, AggregateWindowOptions options,
                                 QWidget* parent)
    : QMainWindow(parent), schema_(std::move(schema)), options_(std::move(options)) {
  setWindowTitle(tr("Aggregated scans"));
  view_ = new PointCloudView(this);
  setCentralWidget(view_);
  status_ = new QLabel(tr("No scans loaded"), this);
  statusBar()->addWidget(status_, 1);
  createActions();
  AggregateClickSegmenting::install(this);  // K: positive / negative clicks select an object
  connect(&watcher_, &QFutureWatcher<std::shared_ptr<Loaded>>::finished, this,
          &AggregateWindow::onLoaded);
  connectShapes();
  connectBrush();
  connect(view_, &PointCloudView::pointPicked, this, [this](int point) {
    if (point < 0) return;
    const uint32_t id = pickInstance(static_cast<uint32_t>(point));
    status_->setText(id ? tr("Picked instance %1 (in %2 scans)")
                              .arg(id)
                              .arg(annotation_->scansWithInstance(id).size())
                        : tr("No instance under the click"));
  });
  shared_recolour_ = new QTimer(this);
  shared_recolour_->setSingleShot(true);
  shared_recolour_->setInterval(100);  // a brush stroke elsewhere: one recolour, not one a sample
  connect(shared_recolour_, &QTimer::timeout, this, [this] {
    recolour();
    updateActions();
  });
  if (options_.registry) {
    registry_listener_ = options_.registry->addListener(
        [this](const std::string& label_path, const DocumentChange&) {
          onSharedChange(label_path);
        });
  }
  heartbeat_ = new QTimer(this);
  heartbeat_->setInterval(static_cast<int>(kDefaultHeartbeatMs));
  connect(heartbeat_, &QTimer::timeout, this, &AggregateWindow::heartbeatLocks);
  banner_ = new QToolBar(tr("Read-only scans"), this);
  banner_->setObjectName("aggregate-read-only");
  banner_->setMovable(false);
  banner_label_ = new QLabel(banner_);
  banner_label_->setStyleSheet("QLabel { background: #f6d155; padding: 4px; }");
  banner_->addWidget(banner_label_);
  retry_ = banner_->addAction(tr("Try again"));
  retry_->setObjectName("aggregate-retry-locks");
  retry_->setToolTip(tr("Ask again for the locks of the read-only scans"));
  connect(retry_, &QAction::triggered, this, [this] { retryLocks(); });
  addToolBarBreak(Qt::TopToolBarArea);
  addToolBar(Qt::TopToolBarArea, banner_);
  banner_->hide();
  resize(1200, 800);
  updateActions();
}

void AggregateWindow::connectShapes() {
  // The projection of the shape's first move serves the whole shape: the camera holds still
  // while a tool is on.
  auto shape_points = [this](const auto& select) {
    if (!shape_active_) {
      shape_projection_ = view_->projectDrawnPoints();
      shape_eligible_ = eligible(shape_projection_);
      shape_active_ = true;
    }
    return select(shape_projection_, shape_eligible_);
  };
  auto shape_select = [this](DrawnShape shape) {
    const double r = view_->devicePixelRatioOfView();
    return [shape = std::move(shape), r](const ScreenProjection& projection,
                                         const std::vector<uint8_t>& ok) {
      return pointsInDrawnShape(projection, ok, shape, r);
    };
  };
  auto box_select = [shape_select](const QRectF& box) {
    return shape_select(DrawnShape::box(box.left(), box.top(), box.right(), box.bottom()));
  };
  auto lasso_select = [shape_select](const std::vector<float>& xs, const std::vector<float>& ys) {
    return shape_select(DrawnShape::polygon(xs, ys));
  };
  connect(view_->toolInput(), &CloudToolInput::boxMoved, this, [=](QRectF box) {
    if (annotation_) showPreview(shape_points(box_select(box)));
  });
  connect(view_->toolInput(), &CloudToolInput::lassoMoved, this,
          [=](std::vector<float> xs, std::vector<float> ys) {
            if (annotation_) showPreview(shape_points(lasso_select(xs, ys)));
          });
  connect(view_->toolInput(), &CloudToolInput::boxFinished, this,
          [=](QRectF box, Qt::KeyboardModifiers modifiers) {
            if (!annotation_) return;
            const auto points = shape_points(box_select(box));
            shape_active_ = false;
            report(applyToDisplayPoints(points, strokeModeFor(modifiers)), tr("Edited"));
          });
  connect(view_->toolInput(), &CloudToolInput::lassoFinished, this,
          [=](std::vector<float> xs, std::vector<float> ys, Qt::KeyboardModifiers modifiers) {
            if (!annotation_) return;
            const auto points = shape_points(lasso_select(xs, ys));
            shape_active_ = false;
            report(applyToDisplayPoints(points, strokeModeFor(modifiers)), tr("Edited"));
          });
}

std::vector<uint8_t> AggregateWindow::eligible(const ScreenProjection& projection) const {
  if (!visible_only_) return {};
  // Seen from the bird's-eye distance (about 90 m) the rendered depth of the cloud sits 2.2% or
  // more nearer than the points' own depth (measured in test_aggregate_window), beyond the main
  // window's 2% default: 3% keeps the front surface and still drops what lies a few metres below.
  return depthVisiblePoints(projection, view_->renderedDepth(),
                            DepthTestOptions().relativeTolerance(0.03f));
}

AggregateWindow::StrokePreview AggregateWindow::preview(
    const std::vector<uint32_t>& display_points) const {
  StrokePreview out;
  if (!annotation_ || display_points.empty()) return out;
  std::set<std::size_t> scans;
  for (uint32_t p : subset_.expand(display_points)) {
    const std::size_t scan = aggregate_->locate(p).scan;
    if (annotation_->isScanReadOnly(scan)) continue;  // a stroke leaves its points alone
    scans.insert(scan);
    ++out.points;
  }
  out.scans = scans.size();
  return out;
}

void AggregateWindow::showPreview(const std::vector<uint32_t>& display_points) {
  const StrokePreview p = preview(display_points);
  status_->setText(tr("Stroke: %1 points in %2 scans (%3)")
                       .arg(p.points)
                       .arg(p.scans)
                       .arg(visible_only_ ? tr("visible points only") : tr("all depths")));
}

QString AggregateWindow::statusText() const { return status_->text(); }

void AggregateWindow::setVisibleOnly(bool on) {
  visible_only_ = on;
  if (visible_only_action_->isChecked() != on) visible_only_action_->setChecked(on);
}

void AggregateWindow::onSharedChange(const std::string& label_path) {
  if (!annotation_) return;
  const std::string key = AnnotationRegistry::keyOf(label_path);
  for (std::size_t s = 0; s < annotation_->scanCount(); ++s) {
    if (AnnotationRegistry::keyOf(annotation_->document(s).labelPath()) == key) {
      shared_recolour_->start();
      return;
    }
  }
}

void AggregateWindow::connectBrush() {
  // Each sample sweeps the brush from the previous one, so a fast drag leaves no gaps.
  auto collect = [this](QPointF pos) {
    const float ratio = static_cast<float>(view_->devicePixelRatioOfView());
    const auto points = pointsInScreenStroke(
        stroke_projection_, stroke_eligible_, static_cast<float>(last_brush_pos_.x()) * ratio,
        static_cast<float>(last_brush_pos_.y()) * ratio, static_cast<float>(pos.x()) * ratio,
        static_cast<float>(pos.y()) * ratio, brush_radius_ * ratio);
    stroke_points_.insert(stroke_points_.end(), points.begin(), points.end());
    last_brush_pos_ = pos;
    std::sort(stroke_points_.begin(), stroke_points_.end());
    stroke_points_.erase(std::unique(stroke_points_.begin(), stroke_points_.end()),
                         stroke_points_.end());
    showPreview(stroke_points_);
  };
  connect(view_->toolInput(), &CloudToolInput::brushPressed, this,
          [this, collect](QPointF pos, Qt::KeyboardModifiers modifiers) {
            if (!annotation_) return;
            stroke_projection_ = view_->projectDrawnPoints();
            stroke_eligible_ = eligible(stroke_projection_);
            stroke_points_.clear();
            stroke_mode_ = strokeModeFor(modifiers);
            last_brush_pos_ = pos;
            collect(pos);
          });
  connect(view_->toolInput(), &CloudToolInput::brushMoved, this, [this, collect](QPointF pos) {
    if (annotation_) collect(pos);
  });
  connect(view_->toolInput(), &CloudToolInput::brushReleased, this, [this] {
    if (!annotation_) return;
    report(applyToDisplayPoints(stroke_points_, stroke_mode_), tr("Edited"));
    stroke_points_.clear();
  });
  connect(view_->toolInput(), &CloudToolInput::brushRadiusWheel, this, [this](int steps) {
    brush_radius_ = std::clamp(brush_radius_ + 2.f * steps, 2.f, 200.f);
    view_->setBrushOutlineRadius(brush_radius_);
  });
  view_->setBrushOutlineRadius(brush_radius_);
}

AggregateWindow::~AggregateWindow() {
  watcher_.waitForFinished();
  releaseLocks();
  if (options_.registry) options_.registry->removeListener(registry_listener_);
}

void AggregateWindow::createActions() {
  QToolBar* bar = addToolBar(tr("Aggregate"));
  bar->setObjectName("aggregate-tools");
  auto* tools = new QActionGroup(this);
  navigate_ = bar->addAction(tr("Navigate"));
  brush_ = bar->addAction(tr("Brush"));
  lasso_ = bar->addAction(tr("Lasso"));
  box_ = bar->addAction(tr("Box"));
  for (QAction* a : {navigate_, brush_, lasso_, box_}) {
    a->setCheckable(true);
    tools->addAction(a);
  }
  navigate_->setChecked(true);
  connect(navigate_, &QAction::triggered, this, [this] { setTool(CloudTool::kNone); });
  connect(brush_, &QAction::triggered, this, [this] { setTool(CloudTool::kBrush); });
  connect(lasso_, &QAction::triggered, this, [this] { setTool(CloudTool::kLasso); });
  connect(box_, &QAction::triggered, this, [this] { setTool(CloudTool::kBox); });
  bar->addSeparator();

  createClassActions(bar);
  colouring_box_ = new QComboBox(this);
  colouring_box_->addItem(tr("Colour by scan"), static_cast<int>(AggregateColouring::kScan));
  colouring_box_->addItem(tr("Colour by class"), static_cast<int>(AggregateColouring::kClass));
  colouring_box_->addItem(tr("Colour by instance"),
                          static_cast<int>(AggregateColouring::kInstance));
  connect(colouring_box_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int) {
    setColouring(static_cast<AggregateColouring>(colouring_box_->currentData().toInt()));
  });
  bar->addWidget(colouring_box_);
  bar->addSeparator();

  undo_ = bar->addAction(tr("Undo"));
  undo_->setShortcut(QKeySequence::Undo);
  connect(undo_, &QAction::triggered, this, [this] { report(undo(), tr("Undone")); });
  redo_ = bar->addAction(tr("Redo"));
  redo_->setShortcut(QKeySequence::Redo);
  connect(redo_, &QAction::triggered, this, [this] { report(redo(), tr("Redone")); });
  save_ = bar->addAction(tr("Save all scans"));
  save_->setShortcut(QKeySequence::Save);
  connect(save_, &QAction::triggered, this, [this] {
    auto saved = save();
    report(saved.status(), tr("Saved %1 scans").arg(saved ? static_cast<int>(*saved) : 0));
  });
  link_ = bar->addAction(tr("Link instances"));
  link_->setToolTip(tr("One instance id per object through the window (3D box overlap)"));
  connect(link_, &QAction::triggered, this, [this] {
    auto linked = linkInstances();
    report(linked.status(),
           tr("Linked: %1 scan instances renumbered").arg(linked ? static_cast<int>(*linked) : 0));
  });
  mark_moving_ = bar->addAction(tr("Mark moving"));
  mark_moving_->setToolTip(tr("The last stroke's thing points become moving (raw 252-259)"));
  connect(mark_moving_, &QAction::triggered, this, [this] {
    if (!annotation_) return;
    report(afterEdit(annotation_->setMoving(last_selection_, true)), tr("Marked moving"));
  });
  // The instance actions on a second row: on one row they fell into the overflow menu at 1200 px.
  addToolBarBreak();
  instance_bar_ = addToolBar(tr("Instances"));
  instance_bar_->setObjectName("aggregate-instances");
  propagate_ = instance_bar_->addAction(tr("Propagate class"));
  propagate_->setToolTip(tr("The chosen class to the picked instance in every scan"));
  connect(propagate_, &QAction::triggered, this,
          [this] { report(propagateClassToPickedInstance(), tr("Class propagated")); });
  instance_moving_ = instance_bar_->addAction(tr("Instance moving"));
  instance_moving_->setToolTip(tr("The picked instance becomes moving in every scan"));
  connect(instance_moving_, &QAction::triggered, this,
          [this] { report(markPickedInstanceMoving(true), tr("Instance marked moving")); });

  visible_only_action_ = bar->addAction(tr("Visible only"));
  visible_only_action_->setObjectName("aggregate-visible-only");
  visible_only_action_->setShortcut(QKeySequence(tr("V")));
  visible_only_action_->setToolTip(tr("Strokes take only the points not hidden behind others (V)"));
  visible_only_action_->setCheckable(true);
  visible_only_action_->setChecked(visible_only_);
  connect(visible_only_action_, &QAction::toggled, this, &AggregateWindow::setVisibleOnly);

  close_ = new QAction(tr("Close"), this);
  close_->setShortcuts({QKeySequence::Close, QKeySequence(Qt::Key_Escape)});
  close_->setShortcutContext(Qt::WindowShortcut);
  connect(close_, &QAction::triggered, this, &QWidget::close);
  addAction(close_);
}

void AggregateWindow::createClassActions(QToolBar* bar) {
  // The main palette's rows and keys, so that a class is the same key in both windows.
  class_box_ = new QComboBox(this);
  class_box_->setObjectName("aggregate-class");
  const std::vector<PaletteEntry> entries = paletteEntries(schema_);
  for (const PaletteEntry& entry : entries) {
    const Rgb c = schema_.rawColour(entry.raw);
    QPixmap swatch(12, 12);
    swatch.fill(QColor(c.r, c.g, c.b));
    QString text = QString::fromStdString(schema_.rawName(entry.raw));
    if (!entry.key.isEmpty()) text += QString("  (%1)").arg(entry.key.toString());
    class_box_->addItem(QIcon(swatch), text, entry.raw);
    if (entry.key.isEmpty()) continue;
    auto* key = new QAction(this);
    key->setShortcuts(withUsSymbol(entry.key));
    key->setShortcutContext(Qt::WindowShortcut);
    const uint32_t raw = entry.raw;
    connect(key, &QAction::triggered, this, [this, raw] { setCurrentClass(raw); });
    addAction(key);
  }
  class_box_->setToolTip(
      tr("Class a stroke assigns (Shift: a new instance of it); keys as in "
         "the main palette"));
  // Never "unlabelled" by default: a first stroke would erase labels.
  uint32_t start = options_.start_class;
  if (class_box_->findData(start) < 0 || start == 0) {
    start = 0;
    for (const PaletteEntry& entry : entries) {
      if (entry.raw != 0) {
        start = entry.raw;
        break;
      }
    }
  }
  setCurrentClass(start);
  bar->addWidget(class_box_);
}

void AggregateWindow::openWindow(const QString& dataset_root, const QString& sequence,
                                 std::size_t first, std::size_t last) {
  if (watcher_.isRunning()) return;
  dataset_root_ = dataset_root;
  status_->setText(tr("Loading scans %1-%2 of sequence %3...").arg(first).arg(last).arg(sequence));
  // The camera is set now: a turn the user makes while the scans load is kept when they arrive.
  view_->applyCameraPreset(CameraPreset::kBirdsEye);
  const std::string root = dataset_root.toStdString(), seq = sequence.toStdString();
  const LabelSchema schema = schema_;
  const VoxelDisplayOptions display = options_.display;
  watcher_.setFuture(QtConcurrent::run([root, seq, first, last, schema, display] {
    auto out = std::make_shared<Loaded>();
    auto failed = [&out](const std::string& message) {
      out->error = QString::fromStdString(message);
      return out;
    };
    auto dataset = SemanticKittiDataset::open(root, {seq});
    if (!dataset) return failed(dataset.message());
    auto aggregate = SequenceAggregate::build(*dataset, seq, first, last);
    if (!aggregate) return failed(aggregate.message());
    out->aggregate = std::make_unique<SequenceAggregate>(std::move(*aggregate));
    auto annotation = AggregateAnnotation::open(*out->aggregate, schema);
    if (!annotation) return failed(annotation.message());
    out->annotation = std::make_unique<AggregateAnnotation>(std::move(*annotation));
    out->subset = VoxelDisplaySubset::build(out->aggregate->positions(), display);
    ScanEntry entry = out->aggregate->entry(0);
    out->display = std::make_shared<const ViewedScan>(
        makeViewedScan(entry, displayScan(*out->aggregate, out->subset), std::nullopt));
    return out;
  }));
}

void AggregateWindow::onLoaded() {
  std::shared_ptr<Loaded> result = watcher_.result();
  if (!result->error.isEmpty()) {
    status_->setText(result->error);
    emit loaded(false, result->error);
    return;
  }
  releaseLocks();  // of the window shown before
  annotation_.reset();
  aggregate_ = std::move(result->aggregate);
  annotation_ = std::move(result->annotation);
  subset_ = std::move(result->subset);
  last_selection_.clear();
  picked_instance_ = 0;
  if (options_.registry) {
    // Scans another window shows are its documents (with its edits); this window's
    // labels read for them are dropped.
    if (Status shared = annotation_->shareDocuments(*options_.registry); !shared) {
      annotation_.reset();
      status_->setText(QString::fromStdString(shared.message()));
      emit loaded(false, QString::fromStdString(shared.message()));
      return;
    }
  }
  const QString lock_notes = lockScans();
  view_->setScan(result->display);
  recolour();
  const RegisteredWindow& window = aggregate_->window();
  const QString message = tr("Sequence %1, scans %2-%3: %4 points, %5 drawn")
                              .arg(QString::fromStdString(window.sequence))
                              .arg(window.first)
                              .arg(window.last)
                              .arg(aggregate_->size())
                              .arg(subset_.voxelCount());
  setWindowTitle(tr("Aggregated scans - %1").arg(message));
  status_->setText(lock_notes.isEmpty() ? message : message + " - " + lock_notes);
  updateActions();
  emit loaded(true, message);
}

void AggregateWindow::setTool(CloudTool tool) {
  view_->setTool(tool);
  shape_active_ = false;  // the camera may have moved since the last shape
  // QVTKOpenGLNativeWidget hands mouse events to VTK before the widget's own handlers run.
  if (QVTKInteractor* interactor = view_->interactor()) {
    if (tool == CloudTool::kNone) {
      interactor->Enable();
    } else {
      interactor->Disable();
    }
  }
  QAction* action = tool == CloudTool::kBrush   ? brush_
                    : tool == CloudTool::kLasso ? lasso_
                    : tool == CloudTool::kBox   ? box_
                                                : navigate_;
  action->setChecked(true);
  emit toolChanged(tool);
}

void AggregateWindow::setCurrentClass(uint32_t raw) {
  const int index = class_box_->findData(raw);
  if (index >= 0) class_box_->setCurrentIndex(index);
}

uint32_t AggregateWindow::currentClass() const { return class_box_->currentData().toUInt(); }

void AggregateWindow::setColouring(AggregateColouring colouring) {
  colouring_ = colouring;
  const int index = colouring_box_->findData(static_cast<int>(colouring));
  if (index >= 0 && index != colouring_box_->currentIndex()) {
    colouring_box_->setCurrentIndex(index);  // comes back here through the signal
    return;
  }
  recolour();
}

void AggregateWindow::recolour() {
  if (!annotation_) return;
  view_->setPointColours(displayColours(*annotation_, subset_, colouring_));
  view_->requestRender();
}

std::vector<uint32_t> AggregateWindow::displayPointsInBox(const QRectF& box) const {
  if (!annotation_) return {};
  const ScreenProjection projection = view_->projectDrawnPoints();
  return pointsInDrawnShape(projection, eligible(projection),
                            DrawnShape::box(box.left(), box.top(), box.right(), box.bottom()),
                            view_->devicePixelRatioOfView());
}

std::vector<uint32_t> AggregateWindow::displayPointsInPolygon(std::vector<float> xs,
                                                              std::vector<float> ys) const {
  if (!annotation_) return {};
  const ScreenProjection projection = view_->projectDrawnPoints();
  return pointsInDrawnShape(projection, eligible(projection), DrawnShape::polygon(xs, ys),
                            view_->devicePixelRatioOfView());
}

Status AggregateWindow::applyToDisplayPoints(const std::vector<uint32_t>& display_points,
                                             StrokeMode mode) {
  if (!annotation_) return badInput("no scans are aggregated");
  if (display_points.empty()) return badInput("the stroke covers no points");
  last_selection_ = subset_.expand(display_points);
  const uint32_t semantic = currentClass();
  Status status;
  if (mode == StrokeMode::kNewInstance) {
    auto id = annotation_->createInstance(last_selection_, semantic);
    status = id.status();
  } else {
    status = annotation_->assignClass(last_selection_, semantic);
  }
  if (status) emit edited();
  return afterEdit(status);
}

Status AggregateWindow::afterEdit(Status status) {
  recolour();
  updateActions();
  return status;
}

uint32_t AggregateWindow::pickInstance(uint32_t display_point) {
  picked_instance_ = 0;
  if (annotation_ && display_point < subset_.voxelCount()) {
    const uint32_t label = annotation_->labelOf(subset_.displayPoints()[display_point]);
    const uint32_t semantic = PanopticLabels::semanticOf(label);
    if (schema_.isThing(schema_.toLearning(semantic))) {
      picked_instance_ = PanopticLabels::instanceOf(label);
    }
  }
  updateActions();
  return picked_instance_;
}

Status AggregateWindow::propagateClassToPickedInstance() {
  if (!annotation_ || picked_instance_ == 0) return badInput("pick an instance first");
  return afterEdit(annotation_->propagateInstanceClass(picked_instance_, currentClass()));
}

Status AggregateWindow::markPickedInstanceMoving(bool moving) {
  if (!annotation_ || picked_instance_ == 0) return badInput("pick an instance first");
  return afterEdit(annotation_->markInstanceMoving(picked_instance_, moving));
}

Status AggregateWindow::undo() { return moveInHistory(false); }
Status AggregateWindow::redo() { return moveInHistory(true); }

Status AggregateWindow::moveInHistory(bool forward) {
  if (!annotation_) return badInput("no scans are aggregated");
  return afterEdit(forward ? annotation_->redo() : annotation_->undo());
}

QString AggregateWindow::askAboutDiskChanges(const std::vector<std::size_t>& scans) {
  if (!options_.disk_change_answer.isEmpty()) return options_.disk_change_answer;
  QStringList names;
  for (std::size_t s : scans) {
    names << QString::fromStdString(annotation_->document(s).labelPath());
  }
  // The main window's three answers; the other edited scans are saved whichever is chosen.
  return askAboutDiskChange(
      this, {tr("Label files changed on disk"),
             tr("%1 changed on disk since this window read them (another annotator, window "
                "or program saved them). Saving now would replace those labels.")
                 .arg(names.join(", ")),
             tr("Keep theirs (reload, drop these edits)"), tr("Save copies (.mine.label)")});
}

Status AggregateWindow::reloadFromDisk(const std::vector<std::size_t>& scans) {
  const Status reloaded = annotation_->keepLabelsOnDisk(scans);
  QStringList paths;
  for (std::size_t s : scans) {
    const AnnotationDocument& doc = annotation_->document(s);
    Result<bool> changed = doc.labelFileChangedOnDisk();
    if (!doc.isDirty() && changed && !*changed) {
      paths << QString::fromStdString(doc.labelPath());
    }
  }
  recolour();
  updateActions();
  if (!paths.isEmpty()) emit labelFilesReloaded(paths);
  return reloaded;
}

Result<std::size_t> AggregateWindow::save() {
  if (!annotation_) return badInput("no scans are aggregated");
  const std::vector<std::size_t> dirty = annotation_->dirtyScans();
  auto changed = annotation_->scansChangedOnDisk();
  if (!changed) return changed.error();
  std::vector<std::size_t> overwrite;
  QStringList copies;
  Status reloaded;
  std::vector<std::size_t> kept;  // reloaded, not written
  if (!changed->empty()) {
    const QString answer = askAboutDiskChanges(*changed);
    if (answer == "theirs") {
      reloaded = reloadFromDisk(*changed);
      kept = *changed;
    }
    if (answer == "overwrite") overwrite = *changed;
    if (answer == "copy") {
      for (std::size_t s : *changed) {
        auto copy = annotation_->saveCopy(s);
        if (!copy) return copy.error();
        copies << QString::fromStdString(*copy);
      }
    }
  }
  auto saved = annotation_->save(overwrite);
  if (!reloaded) {
    saved = badInput(reloaded.message() + (saved ? "" : "; " + saved.message()));
  }
  if (!copies.isEmpty() && !saved) {
    // The changed files were refused as expected; say where their edits went.
    saved = badInput(saved.message() + "; the edits of those scans were saved to " +
                     copies.join(", ").toStdString());
  }
  updateActions();
  // The scans that were dirty and are clean now were written (all of them unless one failed).
  const std::vector<std::size_t> still_dirty = annotation_->dirtyScans();
  QStringList written;
  for (std::size_t scan : dirty) {
    if (std::find(still_dirty.begin(), still_dirty.end(), scan) != still_dirty.end()) continue;
    if (std::find(kept.begin(), kept.end(), scan) != kept.end()) continue;
    written << QString::fromStdString(annotation_->document(scan).labelPath());
  }
  if (!written.isEmpty()) emit labelFilesSaved(written);
  return saved;
}

Result<std::size_t> AggregateWindow::linkInstances() {
  if (!annotation_) return badInput("no scans are aggregated");
  auto linked = annotation_->linkInstances();
  (void)afterEdit(linked.status());  // the caller reads the same status in `linked`
  return linked;
}

void AggregateWindow::report(const Status& status, const QString& done) {
  status_->setText(status ? done : QString::fromStdString(status.message()));
}

void AggregateWindow::updateActions() {
  const bool ready = annotation_ != nullptr;
  undo_->setEnabled(ready && annotation_->canUndo());
  undo_->setText(ready && annotation_->canUndo()
                     ? tr("Undo %1").arg(QString::fromStdString(annotation_->undoName()))
                     : tr("Undo"));
  redo_->setEnabled(ready && annotation_->canRedo());
  save_->setEnabled(ready && annotation_->isDirty());
  link_->setEnabled(ready);
  mark_moving_->setEnabled(ready && !last_selection_.empty());
  propagate_->setEnabled(ready && picked_instance_ != 0);
  instance_moving_->setEnabled(ready && picked_instance_ != 0);
}

QString AggregateWindow::lockScans() {
  const std::size_t count = aggregate_->scanCount();
  scan_names_.assign(count, std::string());
  holds_lock_.assign(count, false);
  lock_free_.assign(count, false);
  for (std::size_t s = 0; s < count; ++s) scan_names_[s] = scanName(aggregate_->entry(s));
  locks_ = options_.locks;
  const std::string db_path = ProjectDatabase::defaultPath(dataset_root_.toStdString());
  if (!locks_ && std::filesystem::exists(db_path)) {
    // A window of its own (no main window's locks to share): as the main window does, only a
    // dataset that has a database gets one; viewing never creates it.
    auto db = ProjectDatabase::open(db_path);
    if (!db) {
      return tr("project database: %1 (scan locks are off)")
          .arg(QString::fromStdString(db.message()));
    }
    locks_ = std::make_shared<HeldScanLocks>(std::make_shared<ProjectDatabase>(std::move(*db)),
                                             currentIdentity());
  }
  if (!locks_) return {};
  QStringList notes;
  for (std::size_t s = 0; s < count; ++s) {
    const QString note = lockScan(s);
    if (!note.isEmpty()) notes << note;
  }
  // Beats the locks held and asks after the scans held elsewhere.
  heartbeat_->start();
  showReadOnlyBanner();
  return notes.join("; ");
}

QString AggregateWindow::lockScan(std::size_t s) {
  auto attempt = locks_->acquire(scan_names_[s]);
  // As in the main window: a database error leaves the scan editable and says so.
  if (!attempt) return QString::fromStdString(attempt.message());
  lock_free_[s] = false;
  if (!attempt->acquired) {
    annotation_->setScanReadOnly(s, "held by " + describeLockOwner(attempt->holder->owner));
    return {};
  }
  holds_lock_[s] = true;
  annotation_->setScanReadOnly(s, {});
  if (!attempt->taken_over) return {};
  return tr("took over the lock of %1 from %2 (%3)")
      .arg(QString::fromStdString(scan_names_[s]),
           QString::fromStdString(describeLockOwner(attempt->taken_over->owner)),
           QString::fromStdString(attempt->takeover_reason));
}

std::size_t AggregateWindow::retryLocks() {
  if (!annotation_ || !locks_) return 0;
  QStringList notes;
  std::vector<std::size_t> taken, reload;
  for (std::size_t s : annotation_->readOnlyScans()) {
    if (holds_lock_[s]) continue;
    const QString note = lockScan(s);
    if (!note.isEmpty()) notes << note;
    if (!holds_lock_[s]) continue;
    taken.push_back(s);
    // Read-only here, the scan has no edits of this window, unless a heartbeat lost its lock
    // after edits: those stay, and their save asks about the file as usual.
    const AnnotationDocument& doc = annotation_->document(s);
    Result<bool> changed = doc.labelFileChangedOnDisk();
    if (!changed) notes << QString::fromStdString(changed.message());
    if (!doc.isDirty() && changed && *changed) reload.push_back(s);
  }
  if (!reload.empty()) {
    if (Status s = reloadFromDisk(reload); !s) notes << QString::fromStdString(s.message());
  }
  showReadOnlyBanner();
  recolour();
  updateActions();
  const QString done = taken.empty() ? tr("The read-only scans are still held")
                                     : tr("%1 scans editable again").arg(taken.size());
  status_->setText(notes.isEmpty() ? done : done + " - " + notes.join("; "));
  return taken.size();
}

void AggregateWindow::setHeartbeatIntervalMs(int ms) { heartbeat_->setInterval(ms); }

void AggregateWindow::heartbeatLocks() {
  if (!locks_ || !annotation_) return;
  bool changed = false;
  for (std::size_t s = 0; s < holds_lock_.size(); ++s) {
    if (!holds_lock_[s]) continue;
    if (Status beat = locks_->heartbeat(scan_names_[s]); !beat) {
      // Taken over while this window was silent: its edits here can no longer be saved. The
      // release only drops our row if one is left; the new holder's row is not ours to touch.
      (void)locks_->release(scan_names_[s]);
      holds_lock_[s] = false;
      annotation_->setScanReadOnly(s, beat.message());
      changed = true;
    }
  }
  for (std::size_t s : annotation_->readOnlyScans()) {
    if (holds_lock_[s]) continue;
    auto holder = locks_->liveHolder(scan_names_[s]);
    if (!holder) continue;  // asked again at the next beat
    const bool free = !*holder;
    changed = changed || free != lock_free_[s];
    lock_free_[s] = free;
  }
  if (!changed) return;
  showReadOnlyBanner();
  updateActions();
  recolour();
}

void AggregateWindow::releaseLocks() {
  heartbeat_->stop();
  if (locks_) {
    for (std::size_t s = 0; s < holds_lock_.size(); ++s) {
      // A lock that fails to go (database unreachable) turns stale and is taken over later.
      if (holds_lock_[s]) (void)locks_->release(scan_names_[s]);
    }
  }
  holds_lock_.assign(holds_lock_.size(), false);
  locks_.reset();
}

std::vector<std::string> AggregateWindow::lockedScans() const {
  std::vector<std::string> scans;
  for (std::size_t s = 0; s < holds_lock_.size(); ++s) {
    if (holds_lock_[s]) scans.push_back(scan_names_[s]);
  }
  return scans;
}

void AggregateWindow::showReadOnlyBanner() {
  QStringList held, free;
  if (annotation_) {
    for (std::size_t s : annotation_->readOnlyScans()) {
      const QString name = QString::fromStdString(scanName(aggregate_->entry(s)));
      held << tr("%1 (%2)").arg(name, QString::fromStdString(annotation_->readOnlyReason(s)));
      if (s < lock_free_.size() && lock_free_[s]) free << name;
    }
  }
  QString text;
  if (!held.isEmpty()) {
    text = tr("Read-only here: %1. Strokes and tools leave their points alone and Save does not "
              "write them.")
               .arg(held.join(", "));
  }
  if (!free.isEmpty()) text += tr(" Free now: %1 (Try again to edit).").arg(free.join(", "));
  banner_label_->setText(text);
  banner_->setVisible(!held.isEmpty());
}

QString AggregateWindow::readOnlyText() const {
  return banner_->isHidden() ? QString() : banner_label_->text();
}

void AggregateWindow::closeEvent(QCloseEvent* event) {
  if (!annotation_ || !annotation_->isDirty()) {
    releaseLocks();
    return event->accept();
  }
  QString answer = options_.unsaved_answer;
  if (answer.isEmpty()) {
    const auto button = QMessageBox::question(
        this, tr("Unsaved changes"),
        tr("%1 scans have unsaved changes. Save them?").arg(annotation_->dirtyScans().size()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    answer = button == QMessageBox::Save      ? "save"
             : button == QMessageBox::Discard ? "discard"
                                              : "cancel";
  }
  if (answer == "cancel") return event->ignore();
  if (answer == "discard") {
    // The documents may be shared with the main window: take this window's edits back out,
    // then whatever else no save holds (a main-window edit on top refuses the group undo).
    while (annotation_->canUndo() && annotation_->undo()) {
    }
    // Unreachable saved labels (rare: a save, undo, then a new edit) stay as they are; the
    // window closes either way and the files on disk are untouched.
    (void)annotation_->revertToSaved();
  }
  if (answer == "save") {
    auto saved = save();
    if (!saved) {
      status_->setText(QString::fromStdString(saved.message()));
      return event->ignore();
    }
  }
  releaseLocks();
  event->accept();
}

}  // namespace lps

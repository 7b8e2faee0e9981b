#include "widgets/editing/AnnotationController.h"

#include <algorithm>

namespace lps {

StrokeMode strokeModeFor(Qt::KeyboardModifiers modifiers) {
  if (modifiers & Qt::ShiftModifier) return StrokeMode::kNewInstance;
  if (modifiers & Qt::ControlModifier) return StrokeMode::kExtendInstance;
  return StrokeMode::kAssignClass;
}

AnnotationController::AnnotationController(LabelSchema schema, EditingOptions options,
                                           QObject* parent)
    : QObject(parent), schema_(std::move(schema)), options_(options) {
  autosave_timer_.setInterval(options_.autosave_timer_ms);
  connect(&autosave_timer_, &QTimer::timeout, this, &AnnotationController::tickAutosave);
}

AnnotationController::~AnnotationController() {
  // Another window may hold the document on: it must not call back into this object.
  if (document_) document_->removeObserver(observer_id_);
}

Result<std::shared_ptr<AnnotationDocument>> AnnotationController::documentFor(
    const ViewedScanPtr& scan, const std::string& label_path, bool& made) {
  made = false;
  auto make = [&]() -> Result<AnnotationDocument> {
    made = true;
    // Labels first, a prediction next (the annotator corrects the network), else nothing.
    PanopticLabels labels(std::vector<uint32_t>(scan->pointCount(), 0u));
    Provenance loaded_as = Provenance::kGroundTruth;
    if (scan->hasLabels()) {
      labels = *scan->labels;
    } else if (scan->hasPrediction()) {
      labels = *scan->prediction;
      loaded_as = Provenance::kPredicted;
    }
    // The document shares the scan's points with the view data instead of copying them.
    std::shared_ptr<const Scan> points(scan, &scan->scan);
    Result<AnnotationDocument> doc =
        AnnotationDocument::create(points, std::move(labels), schema_, label_path, {}, loaded_as);
    // A cached scan may hold labels read before another window saved the file.
    if (doc && scan->hasLabels()) doc->noteLabelsWereRead(*scan->labels);
    return doc;
  };
  if (registry_) return registry_->acquire(label_path, scan->pointCount(), make);
  Result<AnnotationDocument> doc = make();
  if (!doc) return doc.error();
  return std::make_shared<AnnotationDocument>(std::move(*doc));
}

bool AnnotationController::open(ViewedScanPtr scan, const std::string& label_path) {
  close(false);
  if (!scan) return false;
  bool made = false;
  Result<std::shared_ptr<AnnotationDocument>> doc = documentFor(scan, label_path, made);
  if (!doc) {
    emit editRejected(QString::fromStdString(doc.message()));
    return false;
  }
  scan_ = std::move(scan);
  document_ = std::move(*doc);
  document_->setReadOnly(label_path == read_only_path_ ? read_only_reason_ : std::string());
  document_->enableAutosave(JournalOptions().syncIntervalSeconds(options_.autosave_sync_seconds));
  observer_id_ = document_->addObserver([this](const DocumentChange& change) {
    if (!change.points.empty()) emit labelsChanged(change.points);
    emit historyChanged();
  });
  active_instance_.reset();
  autosave_warned_ = false;
  emit documentOpened();
  // A document another window holds was offered its journal when it was made.
  if (made && document_->hasRecoverableJournal()) {
    const QString path = QString::fromStdString(label_path);
    const RecoveryChoice choice = ask_recovery_ ? ask_recovery_(path) : RecoveryChoice::kKeep;
    if (choice == RecoveryChoice::kRecover) {
      Result<RecoveryReport> report = document_->recoverFromJournal();
      if (report) {
        emit recovered(static_cast<int>(report->records_replayed),
                       static_cast<int>(report->points_touched));
      } else {
        emit editRejected(QString::fromStdString(report.message()));
      }
    } else if (choice == RecoveryChoice::kDiscard) {
      check(document_->discardJournal());
    }
  }
  autosave_timer_.start();
  emit historyChanged();
  return true;
}

void AnnotationController::close(bool discard_journal) {
  autosave_timer_.stop();
  if (document_) {
    if (in_stroke_) endStroke();
    if (discard_journal)
      check(document_->discardJournal());
    else
      check(document_->flushAutosave());
  }
  const bool had = document_ != nullptr;
  if (document_) document_->removeObserver(observer_id_);
  document_.reset();
  scan_.reset();
  editable_.clear();
  active_instance_.reset();
  if (had) {
    emit documentClosed();
    emit historyChanged();
  }
}

void AnnotationController::setCurrentClass(uint32_t raw) { current_class_ = raw; }

void AnnotationController::setActiveInstance(std::optional<InstanceRef> instance) {
  active_instance_ = instance;
}

std::vector<uint32_t> AnnotationController::editableOnly(std::vector<uint32_t> points) const {
  if (editable_.empty()) return points;
  points.erase(std::remove_if(points.begin(), points.end(),
                              [&](uint32_t p) { return p >= editable_.size() || !editable_[p]; }),
               points.end());
  return points;
}

bool AnnotationController::check(const Status& status) {
  if (status) return true;
  emit editRejected(QString::fromStdString(status.message()));
  return false;
}

void AnnotationController::beginStroke(StrokeMode mode) {
  if (!document_ || in_stroke_) return;
  if (document_->isReadOnly()) {
    emit editRejected(QString::fromStdString(document_->readOnlyReason()));
    return;
  }
  in_stroke_ = true;
  stroke_mode_ = mode;
  stroke_made_instance_ = false;
  document_->beginStroke();
}

void AnnotationController::strokePoints(std::vector<uint32_t> points) {
  if (!document_ || !in_stroke_) return;
  applySample(std::move(points));
}

void AnnotationController::endStroke() {
  if (!document_ || !in_stroke_) return;
  in_stroke_ = false;
  document_->endStroke();
}

void AnnotationController::applyToPoints(StrokeMode mode, std::vector<uint32_t> points) {
  beginStroke(mode);
  strokePoints(std::move(points));
  endStroke();
}

void AnnotationController::applySample(std::vector<uint32_t> points) {
  points = editableOnly(std::move(points));
  if (points.empty()) return;
  switch (stroke_mode_) {
    case StrokeMode::kAssignClass:
      check(document_->assignClass(points, current_class_));
      break;
    case StrokeMode::kNewInstance:
      // The stroke's first sample makes the instance, the later ones grow it.
      if (!stroke_made_instance_) {
        Result<uint32_t> id = document_->createInstance(points, current_class_);
        if (!id) {
          emit editRejected(QString::fromStdString(id.message()));
          return;
        }
        active_instance_ = InstanceRef{current_class_, id.value()};
        stroke_made_instance_ = true;
      } else {
        check(document_->addToInstance(points, *active_instance_));
      }
      break;
    case StrokeMode::kExtendInstance:
      if (!active_instance_) {
        emit editRejected(
            tr("no active instance to extend: make one with Shift or pick one "
               "in the instance panel"));
        return;
      }
      check(document_->addToInstance(points, *active_instance_));
      break;
  }
}

void AnnotationController::setReadOnly(const std::string& label_path, const QString& reason) {
  read_only_path_ = label_path;
  read_only_reason_ = reason.toStdString();
  if (document_ && document_->labelPath() == label_path) document_->setReadOnly(read_only_reason_);
}

bool AnnotationController::undo() {
  if (document_ && document_->isReadOnly()) {
    emit editRejected(QString::fromStdString(document_->readOnlyReason()));
    return false;
  }
  return document_ && document_->undo();
}

bool AnnotationController::redo() {
  if (document_ && document_->isReadOnly()) {
    emit editRejected(QString::fromStdString(document_->readOnlyReason()));
    return false;
  }
  return document_ && document_->redo();
}

bool AnnotationController::save(AnnotationDocument::OnDiskChange on_change) {
  if (!document_) return false;
  const Status status = document_->save(on_change);
  const QString file = QString::fromStdString(document_->labelPath());
  if (!status) {
    emit saveFailed(file, QString::fromStdString(status.message()));
    return false;
  }
  emit saved(file);
  emit historyChanged();
  return true;
}

bool AnnotationController::saveAs(const std::string& label_path) {
  if (!document_) return false;
  const Status status = document_->saveAs(label_path);
  if (!status) {
    emit saveFailed(QString::fromStdString(label_path), QString::fromStdString(status.message()));
    return false;
  }
  emit saved(QString::fromStdString(label_path));
  emit historyChanged();
  return true;
}

bool AnnotationController::saveCopy(const std::string& path) {
  if (!document_) return false;
  if (const Status status = document_->writeCopy(path); !status) {
    emit saveFailed(QString::fromStdString(path), QString::fromStdString(status.message()));
    return false;
  }
  return true;
}

void AnnotationController::tickAutosave() {
  if (!document_) return;
  const Status tick = document_->autosaveTick();
  const Status& last = document_->autosaveStatus();
  const Status& problem = !tick ? tick : last;
  if (!problem && !autosave_warned_) {
    autosave_warned_ = true;  // once per scan: a full disk would repeat it every tick
    emit autosaveProblem(QString::fromStdString(problem.message()));
  }
}

}  // namespace lps

#pragma once
// The editing side of the window: holds the AnnotationDocument of the scan on screen (made from
// the loaded labels when the scan is shown, or the one another window holds for the same label
// file when a registry is set: see model/annotation/AnnotationRegistry.h), turns tool strokes into
// document edits (only on the points the filters leave editable), runs the autosave timer and
// reports what changed so that the views recolour just those points. It knows no view; the window
// wires it up.

#include <QObject>
#include <QString>
#include <QTimer>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/AnnotationRegistry.h"
#include "model/viewing/ViewedScan.h"
#include "widgets/window/StudioOptions.h"

namespace lps {

// What a tool stroke does with the points it covers. Chosen by the modifier held at the start:
// none = assign the palette class, Shift = a new instance of it, Ctrl = extend the active one.
enum class StrokeMode { kAssignClass, kNewInstance, kExtendInstance };
StrokeMode strokeModeFor(Qt::KeyboardModifiers modifiers);

class AnnotationController : public QObject {
  Q_OBJECT
 public:
  // Asked when a scan opens with an autosave journal from an earlier session. kKeep leaves the
  // journal for a later session (nobody could be asked).
  enum class RecoveryChoice { kRecover, kDiscard, kKeep };
  using RecoveryQuestion = std::function<RecoveryChoice(const QString& label_path)>;

  AnnotationController(LabelSchema schema, EditingOptions options, QObject* parent = nullptr);
  ~AnnotationController() override;

  void setRecoveryQuestion(RecoveryQuestion question) { ask_recovery_ = std::move(question); }
  // Documents come from (and are shared through) `registry`, which must outlive this object.
  void setRegistry(AnnotationRegistry* registry) { registry_ = registry; }

  // A new document for `scan` (its labels, else its prediction, else all unlabelled), saving to
  // `label_path`. Offers the journal's edits when there is one. False: the error was reported.
  bool open(ViewedScanPtr scan, const std::string& label_path);
  // Forgets the document; `discard_journal` removes its autosave journal too.
  void close(bool discard_journal);
  bool hasDocument() const { return document_ != nullptr; }
  AnnotationDocument* document() { return document_.get(); }
  const AnnotationDocument* document() const { return document_.get(); }
  const ViewedScanPtr& scan() const { return scan_; }
  bool isDirty() const { return document_ && document_->isDirty(); }

  // The document of `label_path` refuses every edit with `reason` (empty: writable again), now
  // and each time it is reopened (a reload from disk), until the next call: another process
  // holds the scan (widgets/workflow/ProjectReview). Refused edits report editRejected.
  void setReadOnly(const std::string& label_path, const QString& reason);
  bool isReadOnly() const { return document_ && document_->isReadOnly(); }

  // One flag per point that tools may change (the views draw the same points); empty = all.
  void setEditable(std::vector<uint8_t> editable) { editable_ = std::move(editable); }
  const std::vector<uint8_t>& editable() const { return editable_; }

  void setCurrentClass(uint32_t raw);
  uint32_t currentClass() const { return current_class_; }
  void setActiveInstance(std::optional<InstanceRef> instance);
  const std::optional<InstanceRef>& activeInstance() const { return active_instance_; }

  // A brush stroke: every sample's points go into one undo step.
  void beginStroke(StrokeMode mode);
  void strokePoints(std::vector<uint32_t> points);
  void endStroke();
  bool inStroke() const { return in_stroke_; }
  // A lasso or box: one step.
  void applyToPoints(StrokeMode mode, std::vector<uint32_t> points);

  bool undo();
  bool redo();
  // Refuses (saveFailed) by default when the label file changed on disk since it was read.
  bool save(AnnotationDocument::OnDiskChange on_change = AnnotationDocument::OnDiskChange::kRefuse);
  bool saveAs(const std::string& label_path);
  // Writes the labels to `path` without changing the document (AnnotationDocument::writeCopy).
  bool saveCopy(const std::string& path);
  // Reports a failed document operation (instance panel) like a failed stroke.
  bool check(const Status& status);

 signals:
  void documentOpened();
  void documentClosed();
  // Points whose labels changed (ascending), after every edit, undo, redo or recovery.
  void labelsChanged(const std::vector<uint32_t>& points);
  // Dirty state or undo/redo names changed.
  void historyChanged();
  void editRejected(QString message);
  void saveFailed(QString file, QString message);
  void saved(QString file);
  void recovered(int records, int points);
  void autosaveProblem(QString message);

 private:
  // The registry's document of the label file, else a new one from the scan's labels.
  Result<std::shared_ptr<AnnotationDocument>> documentFor(const ViewedScanPtr& scan,
                                                          const std::string& label_path,
                                                          bool& made);
  std::vector<uint32_t> editableOnly(std::vector<uint32_t> points) const;
  void applySample(std::vector<uint32_t> points);
  void tickAutosave();

  LabelSchema schema_;
  EditingOptions options_;
  RecoveryQuestion ask_recovery_;
  ViewedScanPtr scan_;
  AnnotationRegistry* registry_ = nullptr;
  std::shared_ptr<AnnotationDocument> document_;
  int observer_id_ = 0;
  std::vector<uint8_t> editable_;
  uint32_t current_class_ = 0;
  std::optional<InstanceRef> active_instance_;
  bool in_stroke_ = false;
  StrokeMode stroke_mode_ = StrokeMode::kAssignClass;
  bool stroke_made_instance_ = false;
  QTimer autosave_timer_;
  bool autosave_warned_ = false;
  std::string read_only_path_;
  std::string read_only_reason_;
};

}  // namespace lps

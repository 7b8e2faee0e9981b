#pragma once
// One scan being annotated: its labels and per-point provenance, every edit an undoable step,
// views notified of the points that changed, saving atomically and an autosave journal that
// survives a crash. Plain C++ so that the Qt views only observe it.
//
// Label rules of the operations (raw SemanticKITTI ids throughout):
// - Edited points become provenance "manual", or "unlabelled" when their class becomes 0.
// - Assigning a stuff class (or 0) clears the instance id. Assigning a thing class keeps the id
//   of points already in the same id space (car <-> moving car) and sets 0 for the others: an id
//   of another class space means nothing in this one. New instances come only from
//   createInstance / addToInstance / splits.
// - Fresh instance ids are unused by every class of this scan (freeInstanceId), so one id never
//   names a car and a person.
// - Merge keeps the id and class of the first instance. A split keeps the id on the largest part
//   (connectivity) or the part on the negative side of the plane and gives the others fresh ids.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/annotation/EditJournal.h"
#include "model/annotation/InstanceIds.h"
#include "model/annotation/LabelDiff.h"
#include "model/annotation/LabelFileStamp.h"
#include "model/annotation/Provenance.h"
#include "model/annotation/SmallInstances.h"
#include "model/annotation/UndoHistory.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/schema/LabelSchema.h"

namespace lps {

using PointSet = std::vector<uint32_t>;  // point indices; order and duplicates do not matter

// Points p with normal . p + offset > 0 are on the positive side.
struct SplitPlane {
  float nx = 0.f, ny = 0.f, nz = 1.f;
  float offset = 0.f;
};

// The undo step keepLabelsOnDisk makes ("Undo Reload labels from disk").
inline constexpr char kKeepLabelsOnDiskStep[] = "Reload labels from disk";

struct DocumentChange {
  enum class Kind { kEdit, kUndo, kRedo, kRecovered, kSaved };
  Kind kind = Kind::kEdit;
  std::vector<uint32_t> points;  // ascending; empty for kSaved
  uint64_t revision = 0;
  bool dirty = false;
};
using DocumentObserver = std::function<void(const DocumentChange&)>;

struct RecoveryReport {
  std::size_t records_replayed = 0;
  std::size_t points_touched = 0;  // points the replayed records changed on the way
  bool damaged_tail = false;
  std::string tail_problem;
};

class AnnotationDocument {
 public:
  // `provenance` empty: the provenance saved beside `label_path` when it matches `labels`
  // (model/annotation/ProvenanceFile.h), else points with a class get `loaded_as`, the others
  // "unlabelled" (provenanceNote() then says why a sidecar was not used).
  static Result<AnnotationDocument> create(std::shared_ptr<const Scan> scan, PanopticLabels labels,
                                           LabelSchema schema, std::string label_path,
                                           std::vector<Provenance> provenance = {},
                                           Provenance loaded_as = Provenance::kGroundTruth);
  // Reads the scan and, when it exists, the label file (else every point starts unlabelled).
  static Result<AnnotationDocument> open(const std::string& scan_path,
                                         const std::string& label_path, LabelSchema schema,
                                         Provenance loaded_as = Provenance::kGroundTruth);

  AnnotationDocument(AnnotationDocument&&) = default;
  AnnotationDocument& operator=(AnnotationDocument&&) = default;

  const Scan& scan() const { return *scan_; }
  const LabelSchema& schema() const { return schema_; }
  const PanopticLabels& labels() const { return labels_; }
  const std::vector<Provenance>& provenance() const { return provenance_; }
  // Why a provenance file beside the labels was not used; empty when none was refused.
  const std::string& provenanceNote() const { return provenance_note_; }
  std::size_t size() const { return labels_.size(); }
  const std::string& labelPath() const { return label_path_; }
  bool isDirty() const { return !history_.isClean(); }
  // Counts label changes (edits, undos, redos); views compare it to skip stale redraws.
  uint64_t revision() const { return revision_; }

  // While `reason` is not empty every edit, undo, redo and journal recovery is refused with it
  // as the message (another process holds the scan's lock): the one gate all tools pass.
  void setReadOnly(std::string reason) { read_only_reason_ = std::move(reason); }
  bool isReadOnly() const { return !read_only_reason_.empty(); }
  const std::string& readOnlyReason() const { return read_only_reason_; }

  // --- edits; each returns an error and changes nothing on bad input or when read-only ------
  Status assignClass(const PointSet& points, uint32_t semantic);
  Result<uint32_t> createInstance(const PointSet& points, uint32_t thing_semantic);
  Status addToInstance(const PointSet& points, const InstanceRef& instance);
  // The instance's points among `points` keep their class and get instance id 0.
  Status removeFromInstance(const PointSet& points, const InstanceRef& instance);
  // The points keep their (thing) class and get instance id `id`, which the caller chose: the
  // sequence-wide ids of an aggregate of scans (model/aggregation) come from outside one scan.
  Status setInstanceId(const PointSet& points, uint32_t id);
  // Each of `points` gets the label at the same position of `labels` (a network's prediction,
  // see model/prelabel) and `provenance` (unlabelled where the class is 0), as one undo step.
  Status adoptLabels(const PointSet& points, const std::vector<uint32_t>& labels,
                     Provenance provenance, const std::string& name);
  Status mergeInstances(const std::vector<InstanceRef>& instances);
  // Fresh ids of the new parts that remain, in order of part size. Parts below `size` (none by
  // default; the GUI's instance panel asks for 20 points) join the nearest instance of the class
  // (usually another part) or become unlabelled, in the same undo step.
  Result<std::vector<uint32_t>> splitInstanceByConnectivity(
      const InstanceRef& instance, float distance,
      const MinimumInstanceSize& size = MinimumInstanceSize().minPoints(0));
  // Fresh id of the positive side.
  Result<uint32_t> splitInstanceByPlane(const InstanceRef& instance, const SplitPlane& plane);
  // Points become `replacement` (0 unlabelled, or a stuff class), instance 0.
  Status deleteInstance(const InstanceRef& instance, uint32_t replacement = 0);
  Status relabelClass(uint32_t from_semantic, uint32_t to_semantic);
  // Maps thing classes to their moving raw id (252-259) or back; others stay as they are.
  Status setMoving(const PointSet& points, bool moving);

  // Edits between begin and end are one undo step (the samples of one brush stroke).
  void beginStroke();
  void endStroke();
  bool inStroke() const { return in_stroke_; }

  bool canUndo() const { return history_.canUndo(); }
  bool canRedo() const { return history_.canRedo(); }
  std::string undoName() const { return canUndo() ? history_.stepToUndo().name : ""; }
  std::string redoName() const { return canRedo() ? history_.stepToRedo().name : ""; }
  bool undo();  // false when there is nothing to undo or the document is read-only
  bool redo();
  const UndoHistory& history() const { return history_; }

  // --- saving -------------------------------------------------------------------------------
  // Atomic write to the label path (keeping `.bak`) and of the provenance beside it; clears
  // dirty and deletes the journal. On failure the old label file, the edits and the journal stay.
  // When the label file changed on disk since the document read or last wrote it (another
  // window or program saved it), kRefuse fails and writes nothing; kOverwrite replaces it.
  enum class OnDiskChange { kRefuse, kOverwrite };
  Status save(OnDiskChange on_change = OnDiskChange::kRefuse);
  // Same, to another path, which becomes the document's label path (no check of that path).
  Status saveAs(const std::string& label_path);
  // The labels and provenance written atomically to `path` and nothing else changes: the
  // document still saves to its own label file, whose edits stay unsaved ("Save a copy" when
  // the label file changed on disk).
  Status writeCopy(const std::string& path) const;
  // Undoes (or redoes) back to the labels last saved or read, each step notified like an undo:
  // "Discard" of a document another window shows too. Fails, changing nothing, when those labels
  // can no longer be reached through the history.
  Status revertToSaved();
  // "Keep theirs": the labels now in the label file (another annotator's save; every point
  // unlabelled when the file went away) replace the document's as one undo step named
  // kKeepLabelsOnDiskStep, with the provenance saved beside them when it fits (else ground
  // truth), and the document counts as saved with that file (clean, stamped, journal removed).
  // Undoing the step brings the edits back as unsaved edits over their file: having seen their
  // labels, the next save then replaces them without asking again. Refused when read-only.
  Status keepLabelsOnDisk();
  // Whether the label file differs from what the document read or last wrote there.
  Result<bool> labelFileChangedOnDisk() const;
  // The labels the document starts from were read from its label file earlier (a cached scan):
  // if the file holds other labels now, it changed on disk since they were read.
  void noteLabelsWereRead(const PanopticLabels& read);

  // --- autosave journal (labels/.NNNNNN.label.journal) ---------------------------------------
  void enableAutosave(const JournalOptions& options = {});
  bool autosaveEnabled() const { return autosave_; }
  std::string journalPath() const { return journalPathFor(label_path_); }
  // Outcome of the last journal write (the edit itself succeeded either way), for a warning.
  const Status& autosaveStatus() const { return autosave_status_; }
  Status flushAutosave();
  // For a GUI timer: fsyncs waiting records once the sync interval has passed.
  Status autosaveTick() { return journal_ ? journal_->syncIfDue() : Status::ok(); }
  const EditJournal* journal() const { return journal_ ? journal_.get() : nullptr; }
  // A journal beside the labels that fits them: the GUI offers to recover it when opening.
  bool hasRecoverableJournal() const;
  // Replays the journal's valid records onto the labels this document was opened with; the
  // replayed steps can be undone. Only on a document without edits.
  Result<RecoveryReport> recoverFromJournal();
  // The user declined recovery, or closes without saving and discards the edits.
  Status discardJournal();

  // --- observers ----------------------------------------------------------------------------
  int addObserver(DocumentObserver observer);
  void removeObserver(int id);

 private:
  AnnotationDocument() = default;

  bool isThing(uint32_t semantic) const;
  Status checkWritable() const;
  Status checkPoints(const PointSet& points) const;
  Status checkClass(uint32_t semantic) const;
  Status checkInstanceExists(const InstanceRef& instance) const;
  // Label a point gets from assignClass.
  uint32_t assignedLabel(uint32_t old_label, uint32_t semantic) const;
  template <class NewLabel>
  LabelDiff diffOver(const std::vector<uint32_t>& sorted_points, NewLabel new_label) const;
  // Applies, records (merging within a stroke), journals and notifies.
  void commit(std::string name, LabelDiff diff);
  bool moveInHistory(bool forward);  // undo or redo one step
  // Appends to the journal, creating it at the first change; problems go to autosave_status_.
  void journalStep(JournalRecordKind kind, bool merge, const std::string& name,
                   const LabelDiff& diff);
  // Rewrites a journal past JournalOptions::compact_above_bytes as one diff from its base.
  void compactJournalIfLarge();
  void notify(DocumentChange::Kind kind, std::vector<uint32_t> points);

  std::shared_ptr<const Scan> scan_;
  LabelSchema schema_;
  PanopticLabels labels_;
  std::vector<Provenance> provenance_;
  std::string provenance_note_;
  std::string label_path_;
  std::string read_only_reason_;
  LabelFileStamp disk_stamp_;  // the label file as last read or written
  UndoHistory history_;
  uint64_t revision_ = 0;
  bool in_stroke_ = false;
  bool stroke_has_step_ = false;

  bool autosave_ = false;
  JournalOptions journal_options_;
  std::unique_ptr<EditJournal> journal_;
  JournalHeader journal_header_;
  PanopticLabels journal_base_labels_;  // what the journal's records start from
  std::vector<Provenance> journal_base_provenance_;
  Status autosave_status_;

  std::vector<std::pair<int, DocumentObserver>> observers_;
  int next_observer_id_ = 1;
};

}  // namespace lps

#pragma once
// Editing the scans of an aggregate at once: one AnnotationDocument per scan of the window and a
// group history above them. An edit on aggregate points becomes one step in every scan it
// touches and one group step; undoing the group step undoes each of those scans' steps. Saving
// writes each edited scan's .label atomically (AnnotationDocument::save).
//
// Instance ids in the aggregate are sequence ids: new ones are unused by every thing class in
// every scan of the window, so one id names one object through the window.
//
// Scans may be read-only (setScanReadOnly: another process holds their lock): an edit changes the
// other scans' points only.
//
// The documents may be shared with other windows (shareDocuments): their edits are the scans'
// edits here at once. Undo refuses (and changes nothing) when a scan's history no longer matches
// the group step, e.g. after the main window undid or edited that scan.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/aggregation/InstanceLinking.h"
#include "model/aggregation/SequenceAggregate.h"
#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/AnnotationRegistry.h"
#include "model/core/Result.h"
#include "model/schema/LabelSchema.h"

namespace lps {

class AggregateAnnotation {
 public:
  // Reads each scan's label file when it exists (else its points start unlabelled). The
  // aggregate must outlive this object.
  static Result<AggregateAnnotation> open(const SequenceAggregate& aggregate, LabelSchema schema);

  AggregateAnnotation(AggregateAnnotation&&) = default;
  AggregateAnnotation& operator=(AggregateAnnotation&&) = default;

  const SequenceAggregate& aggregate() const { return *aggregate_; }
  std::size_t scanCount() const { return documents_.size(); }
  const AnnotationDocument& document(std::size_t scan) const { return *documents_[scan]; }
  // Uses the registry's document of each scan some other window holds (the labels read here are
  // dropped for it) and shares the others. Only before the first edit; on the UI thread.
  Status shareDocuments(AnnotationRegistry& registry);
  const LabelSchema& schema() const { return schema_; }

  // A scan this window may not change (another process holds its lock; `reason` says who):
  // edits skip its points, as they skip points the edit filters hide, and save never writes it.
  void setScanReadOnly(std::size_t scan, std::string reason);
  bool isScanReadOnly(std::size_t scan) const { return !read_only_[scan].empty(); }
  const std::string& readOnlyReason(std::size_t scan) const { return read_only_[scan]; }
  std::vector<std::size_t> readOnlyScans() const;

  uint32_t labelOf(uint32_t aggregate_index) const;
  // Labels of every aggregate point, aggregate order (for colouring the view).
  std::vector<uint32_t> aggregateLabels() const;
  // Counts group edits, undos and redos.
  uint64_t revision() const { return revision_; }

  // --- edits on aggregate point indices; an error changes nothing --------------------------
  Status assignClass(const std::vector<uint32_t>& points, uint32_t semantic);
  // The points become one new instance of a thing class with a fresh sequence id (returned).
  Result<uint32_t> createInstance(const std::vector<uint32_t>& points, uint32_t thing_semantic);
  Status setMoving(const std::vector<uint32_t>& points, bool moving);
  // The instance's points in the given scans (empty: all) become moving or static.
  Status markInstanceMoving(uint32_t sequence_id, bool moving,
                            const std::vector<std::size_t>& scans = {});
  // Every thing point with this sequence id, in every scan, gets `semantic` (a thing class),
  // keeping its id and whether it is moving.
  Status propagateInstanceClass(uint32_t sequence_id, uint32_t semantic);
  // Relabels instance ids so that each linked track has one id (see InstanceLinking.h). Returns
  // how many scan instances changed id; none is not an error (and makes no step).
  Result<std::size_t> linkInstances(const InstanceLinkingOptions& options = {});

  // An id no point of any scan of the window has: above the largest in use, else a gap.
  std::optional<uint32_t> freeSequenceId() const;
  // Scans (window indices) holding thing points with this id, ascending.
  std::vector<std::size_t> scansWithInstance(uint32_t sequence_id) const;

  // --- group history --------------------------------------------------------------------------
  bool canUndo() const { return position_ > 0; }
  bool canRedo() const { return position_ < steps_.size(); }
  std::string undoName() const { return canUndo() ? steps_[position_ - 1].name : ""; }
  std::string redoName() const { return canRedo() ? steps_[position_].name : ""; }
  Status undo();
  Status redo();

  // --- saving ---------------------------------------------------------------------------------
  bool isDirty() const;
  std::vector<std::size_t> dirtyScans() const;
  // Saves every dirty scan; returns how many were written. A read-only scan is never written,
  // nor a label file that changed on disk since it was read (AnnotationDocument::save). On a
  // failure the other scans are still saved and the error names every file that was not.
  // Scans in `overwrite` replace their label file even when it changed on disk (the user said
  // so).
  Result<std::size_t> save(const std::vector<std::size_t>& overwrite = {});
  // Dirty editable scans whose label file changed on disk since it was read or last written.
  Result<std::vector<std::size_t>> scansChangedOnDisk() const;
  // "Keep theirs" for these scans: each reloads its label file (AnnotationDocument::
  // keepLabelsOnDisk: their labels, the scan clean), together one group step that undo takes
  // back. A read-only scan, or one whose file cannot be read, is left as it is and named in the
  // error; the others are reloaded all the same.
  Status keepLabelsOnDisk(const std::vector<std::size_t>& scans);
  // Writes the scan's labels to mineCopyPath of its label file (atomic); the scan stays dirty and
  // bound to its own file, which may be shared with other windows. Returns the copy's path.
  Result<std::string> saveCopy(std::size_t scan) const;
  // "Discard": every dirty scan goes back to the labels last saved or read, edits of other
  // windows sharing its document included (AnnotationDocument::revertToSaved). The error names
  // the scans whose saved labels the history can no longer reach; the others are reverted.
  Status revertToSaved();

 private:
  struct ScanStep {
    std::size_t scan = 0;
    std::size_t position_after = 0;  // the document's history position right after the step
  };
  struct GroupStep {
    std::string name;
    std::vector<ScanStep> scans;
  };
  // One edit of one scan: applies it to the document as one stroke (one document step).
  using ScanEdit =
      std::function<Status(AnnotationDocument&, std::size_t scan, const std::vector<uint32_t>&)>;

  AggregateAnnotation() = default;
  // Runs `edit` on every scan with points in `by_scan`; a failure undoes the scans already
  // edited. Records one group step when something changed.
  Status applyToScans(const std::string& name, const std::vector<std::vector<uint32_t>>& by_scan,
                      const ScanEdit& edit);
  std::vector<std::vector<uint32_t>> instancePoints(uint32_t sequence_id) const;
  bool isThing(uint32_t semantic) const;

  const SequenceAggregate* aggregate_ = nullptr;
  LabelSchema schema_;
  std::vector<std::shared_ptr<AnnotationDocument>> documents_;
  std::vector<std::string> read_only_;  // per scan: why it is read-only, empty when editable
  std::vector<GroupStep> steps_;
  std::size_t position_ = 0;
  uint64_t revision_ = 0;
};

}  // namespace lps

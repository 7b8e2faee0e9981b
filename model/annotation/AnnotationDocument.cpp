#include "model/annotation/AnnotationDocument.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <utility>

#include "model/annotation/JournalChecksum.h"
#include "model/annotation/ProvenanceFile.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"

namespace lps {
namespace {

// The provenance saved beside `label_path` when it matches `labels`, else `loaded_as` for the
// points with a class; `note` says why a provenance file was not used.
std::vector<Provenance> provenanceOnDisk(const std::string& label_path,
                                         const PanopticLabels& labels, Provenance loaded_as,
                                         std::string& note) {
  if (!label_path.empty()) {
    auto kept = readProvenanceFile(label_path, labels);
    if (!kept) note = kept.message() + "; provenance starts from the labels";
    if (kept && !kept->empty()) return std::move(*kept);  // empty: no provenance file
  }
  std::vector<Provenance> provenance(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    provenance[i] = labels.semantic(i) == 0 ? Provenance::kUnlabelled : loaded_as;
  }
  return provenance;
}

// The label file's labels, or every point unlabelled when there is no file.
Result<PanopticLabels> labelsOnDisk(const std::string& label_path, std::size_t point_count) {
  std::error_code ec;
  if (!std::filesystem::exists(label_path, ec)) return PanopticLabels(point_count, 0);
  return readLabelFile(label_path, point_count);
}

}  // namespace

Result<AnnotationDocument> AnnotationDocument::create(std::shared_ptr<const Scan> scan,
                                                      PanopticLabels labels, LabelSchema schema,
                                                      std::string label_path,
                                                      std::vector<Provenance> provenance,
                                                      Provenance loaded_as) {
  if (!scan) return badInput("annotation document: no scan given");
  if (labels.size() != scan->size()) {
    return badInput(label_path + ": " + std::to_string(labels.size()) + " labels for a scan of " +
                    std::to_string(scan->size()) + " points");
  }
  if (!provenance.empty() && provenance.size() != labels.size()) {
    return badInput(label_path + ": " + std::to_string(provenance.size()) +
                    " provenance entries for " + std::to_string(labels.size()) + " points");
  }
  std::string provenance_note;
  if (provenance.empty())
    provenance = provenanceOnDisk(label_path, labels, loaded_as, provenance_note);
  AnnotationDocument doc;
  doc.scan_ = std::move(scan);
  doc.schema_ = std::move(schema);
  doc.labels_ = std::move(labels);
  doc.provenance_ = std::move(provenance);
  doc.label_path_ = std::move(label_path);
  doc.provenance_note_ = std::move(provenance_note);
  if (!doc.label_path_.empty()) {
    // Unreadable counts as absent: a later save then finds the file "changed" and asks.
    Result<LabelFileStamp> stamp = stampLabelFile(doc.label_path_);
    if (stamp) doc.disk_stamp_ = *stamp;
  }
  return doc;
}

Result<AnnotationDocument> AnnotationDocument::open(const std::string& scan_path,
                                                    const std::string& label_path,
                                                    LabelSchema schema, Provenance loaded_as) {
  auto scan = readPointCloud(scan_path);
  if (!scan) return scan.error();
  auto labels = labelsOnDisk(label_path, scan->size());
  if (!labels) return labels.error();
  return create(std::make_shared<const Scan>(std::move(*scan)), std::move(*labels),
                std::move(schema), label_path, {}, loaded_as);
}

// --- steps, strokes, undo ------------------------------------------------------------------

void AnnotationDocument::beginStroke() {
  in_stroke_ = true;
  stroke_has_step_ = false;
}

void AnnotationDocument::endStroke() {
  in_stroke_ = false;
  stroke_has_step_ = false;
}

void AnnotationDocument::commit(std::string name, LabelDiff diff) {
  if (diff.empty()) return;
  const bool merge = in_stroke_ && stroke_has_step_;
  journalStep(JournalRecordKind::kEdit, merge, name, diff);
  diff.applyForward(labels_, provenance_);
  std::vector<uint32_t> points = diff.points();
  history_.record(std::move(name), std::move(diff), merge);
  if (in_stroke_) stroke_has_step_ = true;
  compactJournalIfLarge();
  ++revision_;
  notify(DocumentChange::Kind::kEdit, std::move(points));
}

bool AnnotationDocument::undo() { return moveInHistory(false); }
bool AnnotationDocument::redo() { return moveInHistory(true); }

bool AnnotationDocument::moveInHistory(bool forward) {
  if (isReadOnly() || (forward ? !canRedo() : !canUndo())) return false;
  stroke_has_step_ = false;  // later samples of a stroke start a new step
  const EditStep& step = forward ? history_.stepToRedo() : history_.stepToUndo();
  journalStep(forward ? JournalRecordKind::kRedo : JournalRecordKind::kUndo, false, step.name,
              step.diff);
  if (forward) {
    step.diff.applyForward(labels_, provenance_);
    history_.moveForward();
  } else {
    step.diff.applyBackward(labels_, provenance_);
    history_.moveBack();
  }
  compactJournalIfLarge();
  ++revision_;
  notify(forward ? DocumentChange::Kind::kRedo : DocumentChange::Kind::kUndo, step.diff.points());
  return true;
}

// --- saving --------------------------------------------------------------------------------

Status AnnotationDocument::save(OnDiskChange on_change) {
  if (on_change == OnDiskChange::kRefuse && !label_path_.empty()) {
    Result<bool> changed = labelFileChangedOnDisk();
    if (!changed) return changed.error();
    if (*changed) {
      return badInput(label_path_ +
                      ": the label file changed on disk since it was read; not overwritten "
                      "(the edits are kept)");
    }
  }
  return saveAs(label_path_);
}

Result<bool> AnnotationDocument::labelFileChangedOnDisk() const {
  return labelFileChangedSince(label_path_, disk_stamp_);
}

void AnnotationDocument::noteLabelsWereRead(const PanopticLabels& read) {
  if (disk_stamp_.exists && disk_stamp_.checksum != labelsChecksum(read)) {
    disk_stamp_ = stampOfLabels(read);
  }
}

Status AnnotationDocument::writeCopy(const std::string& path) const {
  if (path.empty()) return badInput("no label file path to save to");
  // The provenance first: if the label file then fails, the new sidecar does not match the
  // labels left on disk and is ignored when they are opened.
  if (auto s = writeProvenanceFile(path, labels_, provenance_); !s) {
    Error e = s.error();
    e.message = "cannot save " + path + ": " + e.message;
    return e;
  }
  return writeLabelFile(path, labels_, AtomicWriteOptions().keepBackup(true));
}

Status AnnotationDocument::revertToSaved() {
  if (isReadOnly()) return badInput(read_only_reason_);
  const std::optional<std::size_t> clean = history_.cleanPosition();
  if (!clean || *clean > history_.size()) {
    return badInput(label_path_ +
                    ": the saved labels can no longer be reached by undo; the edits are kept");
  }
  while (history_.position() > *clean) moveInHistory(false);
  while (history_.position() < *clean) moveInHistory(true);
  return Status::ok();
}

Status AnnotationDocument::keepLabelsOnDisk() {
  if (auto s = checkWritable(); !s) return s;
  if (label_path_.empty()) return badInput("no label file to read the labels from");
  auto theirs = labelsOnDisk(label_path_, size());
  if (!theirs) return theirs.error();
  std::string note;
  const std::vector<Provenance> their_provenance =
      provenanceOnDisk(label_path_, *theirs, Provenance::kGroundTruth, note);
  LabelDiff diff;
  for (std::size_t i = 0; i < size(); ++i) {
    diff.add({static_cast<uint32_t>(i), labels_.raw(i), theirs->raw(i), provenance_[i],
              their_provenance[i]});
  }
  // The label file holds the document's labels from now on: as after a save, the journal of
  // the edits before has done its job (an undo starts a new one from the file's labels).
  if (journal_) {
    autosave_status_ = journal_->remove();
    journal_.reset();
  }
  stroke_has_step_ = false;
  std::vector<uint32_t> points = diff.points();
  if (!diff.empty()) {
    diff.applyForward(labels_, provenance_);
    history_.record(kKeepLabelsOnDiskStep, std::move(diff), false);
    ++revision_;
  }
  // Stamped after reading: if the file was written again in between, the stamp is of the labels
  // read, so that the next save sees that write.
  Result<LabelFileStamp> stamp = stampLabelFile(label_path_);
  disk_stamp_ = stamp ? *stamp : LabelFileStamp{};
  noteLabelsWereRead(*theirs);
  history_.markClean();
  notify(DocumentChange::Kind::kEdit, std::move(points));
  return Status::ok();
}

Status AnnotationDocument::saveAs(const std::string& label_path) {
  if (auto s = writeCopy(label_path); !s) return s;
  // The label file now holds every edit; the journal of the old path has done its job.
  if (journal_) {
    autosave_status_ = journal_->remove();
    journal_.reset();
  }
  label_path_ = label_path;
  Result<LabelFileStamp> written = stampLabelFile(label_path_);
  disk_stamp_ = written ? *written : stampOfLabels(labels_);
  history_.markClean();
  stroke_has_step_ = false;
  notify(DocumentChange::Kind::kSaved, {});
  return Status::ok();
}

// --- observers -----------------------------------------------------------------------------

int AnnotationDocument::addObserver(DocumentObserver observer) {
  observers_.emplace_back(next_observer_id_, std::move(observer));
  return next_observer_id_++;
}

void AnnotationDocument::removeObserver(int id) {
  observers_.erase(std::remove_if(observers_.begin(), observers_.end(),
                                  [id](const auto& o) { return o.first == id; }),
                   observers_.end());
}

void AnnotationDocument::notify(DocumentChange::Kind kind, std::vector<uint32_t> points) {
  if (observers_.empty()) return;
  DocumentChange change{kind, std::move(points), revision_, isDirty()};
  // A copy: with shared documents an observer may add or remove observers while it runs; one
  // removed meanwhile is not called.
  const auto observers = observers_;
  for (const auto& [id, observer] : observers) {
    const bool still = std::any_of(observers_.begin(), observers_.end(),
                                   [id = id](const auto& o) { return o.first == id; });
    if (still) observer(change);
  }
}

}  // namespace lps

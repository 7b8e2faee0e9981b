// AnnotationDocument's autosave journal: starting it, syncing, and replaying it after a crash.

#include <filesystem>
#include <utility>

#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/JournalChecksum.h"

namespace lps {

void AnnotationDocument::journalStep(JournalRecordKind kind, bool merge, const std::string& name,
                                     const LabelDiff& diff) {
  if (!autosave_) return;
  if (label_path_.empty()) {
    autosave_status_ = badInput("autosave needs a label file path to put its journal beside");
    return;
  }
  if (!journal_) {
    // Started at the first change after opening or saving: the base is the labels right now.
    JournalHeader header{scan_->source_path, labels_.size(), labelsChecksum(labels_)};
    auto created = EditJournal::create(journalPath(), header, journal_options_);
    if (!created) {
      autosave_status_ = created.status();
      return;
    }
    journal_ = std::make_unique<EditJournal>(std::move(*created));
    journal_header_ = header;
    journal_base_labels_ = labels_;
    journal_base_provenance_ = provenance_;
  }
  autosave_status_ = journal_->append(kind, merge, name, diff);
}

void AnnotationDocument::compactJournalIfLarge() {
  if (!journal_ || journal_->bytes() <= journal_options_.compact_above_bytes) return;
  LabelDiff since_base;
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    const uint32_t before = journal_base_labels_.raw(i), after = labels_.raw(i);
    since_base.add(
        {static_cast<uint32_t>(i), before, after, journal_base_provenance_[i], provenance_[i]});
  }
  std::vector<JournalRecord> records;
  if (!since_base.empty()) {
    records.push_back({JournalRecordKind::kEdit, false, "Autosaved edits", std::move(since_base)});
  }
  auto replaced = EditJournal::replace(journalPath(), journal_header_, records, journal_options_);
  if (!replaced) {
    autosave_status_ = replaced.status();  // the old journal stays, still complete
    return;
  }
  *journal_ = std::move(*replaced);
}

// --- autosave journal ----------------------------------------------------------------------

void AnnotationDocument::enableAutosave(const JournalOptions& options) {
  autosave_ = true;
  journal_options_ = options;
}

Status AnnotationDocument::flushAutosave() { return journal_ ? journal_->sync() : Status::ok(); }

bool AnnotationDocument::hasRecoverableJournal() const {
  std::error_code ec;
  if (!std::filesystem::exists(journalPath(), ec) || history_.size() != 0) return false;
  auto contents = EditJournal::read(journalPath());
  return contents && !contents->records.empty() && contents->header.point_count == size() &&
         contents->header.base_checksum == labelsChecksum(labels_);
}

Result<RecoveryReport> AnnotationDocument::recoverFromJournal() {
  if (auto s = checkWritable(); !s) return s.error();
  if (history_.size() != 0 || journal_) {
    return badInput("recover the autosave journal before editing the scan");
  }
  const std::string path = journalPath();
  auto contents = EditJournal::read(path);
  if (!contents) return contents.error();
  if (contents->header.point_count != size()) {
    return badInput(path + ": written for a scan of " +
                    std::to_string(contents->header.point_count) + " points, this one has " +
                    std::to_string(size()));
  }
  if (contents->header.base_checksum != labelsChecksum(labels_)) {
    return badInput(path + ": written for other labels; " + label_path_ +
                    " changed after the journal was started, so its edits cannot be replayed");
  }

  journal_header_ = contents->header;
  journal_base_labels_ = labels_;
  journal_base_provenance_ = provenance_;
  RecoveryReport report;
  report.damaged_tail = contents->damaged_tail;
  report.tail_problem = contents->tail_problem;
  std::vector<bool> touched(size(), false);
  uint64_t keep_bytes = contents->valid_bytes;
  for (std::size_t r = 0; r < contents->records.size(); ++r) {
    const JournalRecord& rec = contents->records[r];
    bool applied = true;
    switch (rec.kind) {
      case JournalRecordKind::kEdit:
        if ((applied = rec.diff.matchesBefore(labels_))) {
          rec.diff.applyForward(labels_, provenance_);
          history_.record(rec.name, rec.diff, rec.merge_with_previous && history_.canUndo());
        }
        break;
      case JournalRecordKind::kUndo:
        if (history_.canUndo() && history_.stepToUndo().diff == rec.diff) {
          rec.diff.applyBackward(labels_, provenance_);
          history_.moveBack();
        } else if ((applied = rec.diff.matchesAfter(labels_))) {
          // Undo of a step from before the journal (an earlier session): keep it undoable.
          rec.diff.applyBackward(labels_, provenance_);
          history_.record("Undo " + rec.name, rec.diff.inverted(), false);
        }
        break;
      case JournalRecordKind::kRedo:
        if (history_.canRedo() && history_.stepToRedo().diff == rec.diff) {
          rec.diff.applyForward(labels_, provenance_);
          history_.moveForward();
        } else if ((applied = rec.diff.matchesBefore(labels_))) {
          rec.diff.applyForward(labels_, provenance_);
          history_.record(rec.name, rec.diff, false);
        }
        break;
    }
    if (!applied) {
      report.damaged_tail = true;
      report.tail_problem = "record " + std::to_string(r) + " does not fit the labels before it";
      keep_bytes = r == 0 ? contents->header_bytes : contents->record_ends[r - 1];
      break;
    }
    for (const auto& c : rec.diff.changes()) touched[c.point] = true;
    ++report.records_replayed;
  }

  std::vector<uint32_t> points;
  for (std::size_t i = 0; i < touched.size(); ++i) {
    if (touched[i]) points.push_back(static_cast<uint32_t>(i));
  }
  report.points_touched = points.size();

  // Keep journalling onto the same file, behind the records just replayed.
  autosave_ = true;
  auto resumed = EditJournal::resume(path, keep_bytes, journal_options_);
  if (resumed) {
    journal_ = std::make_unique<EditJournal>(std::move(*resumed));
  } else {
    autosave_status_ = resumed.status();
  }
  ++revision_;
  notify(DocumentChange::Kind::kRecovered, std::move(points));
  return report;
}

Status AnnotationDocument::discardJournal() {
  if (journal_) {
    Status s = journal_->remove();
    journal_.reset();
    return s;
  }
  std::error_code ec;
  std::filesystem::remove(journalPath(), ec);
  if (ec)
    return badInput("cannot delete the autosave journal " + journalPath() + ": " + ec.message());
  return Status::ok();
}

}  // namespace lps

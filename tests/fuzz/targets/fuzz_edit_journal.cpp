// The autosave journal (labels/.NNNNNN.label.journal): a checksummed header, then checksummed
// edit / undo / redo records, as EditJournal writes them.

#include "model/annotation/EditJournal.h"
#include "model/io/AtomicFile.h"
#include "tests/fuzz/FuzzTarget.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) {
  return outcomeOf(EditJournal::parse(bytes, "fuzz.journal"));
}

LabelDiff diffOf(uint32_t first, uint32_t count, uint32_t after) {
  LabelDiff diff;
  for (uint32_t p = first; p < first + count; ++p) {
    diff.add({p, 0u, after, Provenance::kUnlabelled, Provenance::kManual});
  }
  return diff;
}

std::vector<Seed> seeds() {
  const std::string path = writeScratchFile("seed/.000000.label.journal", "");
  auto journal = EditJournal::create(path, {"sequences/00/velodyne/000000.bin", 20, 0x1234});
  if (!journal) return {};
  bool written = journal->append(JournalRecordKind::kEdit, false, "Brush", diffOf(2, 3, 10)) &&
                 journal->append(JournalRecordKind::kEdit, true, "Brush", diffOf(5, 2, 10)) &&
                 journal->append(JournalRecordKind::kUndo, false, "Brush", diffOf(2, 5, 10)) &&
                 journal->append(JournalRecordKind::kRedo, false, "Brush", diffOf(2, 5, 10)) &&
                 journal->append(JournalRecordKind::kEdit, false, "Class", diffOf(0, 20, 40));
  if (!written || !journal->sync()) return {};
  auto bytes = readWholeFile(path);
  MutationOptions o;
  o.header_bytes = 80;  // magic, version, counts, path length and the first record's length
  return {{"five_records", bytes ? *bytes : "", o}};
}

}  // namespace

LPS_FUZZ_TARGET(EditJournal, parse, seeds)

}  // namespace lps::fuzz

#pragma once
// The autosave journal of one scan: every edit, undo and redo appended as a checksummed binary
// record to a file beside the labels, so that a crash or `kill -9` loses nothing the user saw.
// Records are written at once (they survive a killed process); fsync, which protects against
// power loss, runs at most every `sync_interval_seconds` and on demand.
//
// File layout (little-endian):
//   header: "LPSJRNL1", u32 version, u64 point count, u64 checksum of the base labels,
//           u32 scan path length, path bytes, u32 CRC-32 of the header bytes before it
//   record: u32 body length, body, u32 CRC-32 of the body
//   body:   u8 kind, u8 flags (bit 0: merge into the previous step), u16 name length, name,
//           u32 change count, per change u32 point, u32 before, u32 after, u8 provenance
//           before, u8 provenance after
// A torn or damaged record ends the valid prefix; recovery replays that prefix only.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/annotation/LabelDiff.h"
#include "model/core/ChainedSetter.h"
#include "model/core/Result.h"

namespace lps {

enum class JournalRecordKind : uint8_t { kEdit = 1, kUndo = 2, kRedo = 3 };

struct JournalRecord {
  JournalRecordKind kind = JournalRecordKind::kEdit;
  bool merge_with_previous = false;  // a later sample of a brush stroke
  std::string name;
  // The step's diff in its forward direction, also for undo (which applies it backwards).
  LabelDiff diff;
};

struct JournalHeader {
  std::string scan_path;
  uint64_t point_count = 0;
  uint64_t base_checksum = 0;  // labelsChecksum() of the labels the edits start from
};

// The time the sync interval is measured on; tests inject a clock they advance by hand.
using JournalClock = std::function<std::chrono::steady_clock::time_point()>;

struct JournalOptions {
  double sync_interval_seconds = 2.0;
  JournalClock clock = [] { return std::chrono::steady_clock::now(); };
  // A brush stroke writes ~30 kB per sample; past this size the document rewrites the journal
  // as one record from the base labels (the recovered history then has one step for it).
  uint64_t compact_above_bytes = 64ull << 20;
  LPS_SETTER(syncIntervalSeconds, sync_interval_seconds)
  LPS_SETTER(clockSource, clock)
  LPS_SETTER(compactAboveBytes, compact_above_bytes)
};

struct JournalContents {
  JournalHeader header;
  std::vector<JournalRecord> records;
  uint64_t header_bytes = 0;
  uint64_t valid_bytes = 0;           // header plus the intact records
  std::vector<uint64_t> record_ends;  // file offset after each intact record
  bool damaged_tail = false;
  std::string tail_problem;  // why reading stopped early, for the recovery report
};

// `labels/000123.label` -> `labels/.000123.label.journal`.
std::string journalPathFor(const std::string& label_path);

class EditJournal {
 public:
  // Creates (or replaces) the journal with just its header, synced to disk.
  static Result<EditJournal> create(const std::string& path, const JournalHeader& header,
                                    const JournalOptions& options = {});
  // Atomically replaces the journal by one holding just `records` (compaction).
  static Result<EditJournal> replace(const std::string& path, const JournalHeader& header,
                                     const std::vector<JournalRecord>& records,
                                     const JournalOptions& options = {});
  // Reopens a journal for appending after its `valid_bytes`, cutting off a damaged tail.
  static Result<EditJournal> resume(const std::string& path, uint64_t valid_bytes,
                                    const JournalOptions& options = {});
  static Result<JournalContents> read(const std::string& path);
  // The same from bytes in memory; `origin` names them in messages.
  static Result<JournalContents> parse(const std::string& bytes, const std::string& origin);

  EditJournal(EditJournal&& other) noexcept;
  EditJournal& operator=(EditJournal&& other) noexcept;
  EditJournal(const EditJournal&) = delete;
  EditJournal& operator=(const EditJournal&) = delete;
  ~EditJournal();

  Status append(const JournalRecord& record);
  Status append(JournalRecordKind kind, bool merge_with_previous, const std::string& name,
                const LabelDiff& diff);
  // fsync now, whatever the interval.
  Status sync();
  // fsync when records wait and the interval has passed; for an idle timer, so that the last
  // edits before a pause reach the disk too.
  Status syncIfDue();
  bool hasUnsyncedRecords() const { return unsynced_; }
  // Closes and deletes the file (after a save, the labels file holds everything).
  Status remove();

  const std::string& path() const { return path_; }
  uint64_t syncCount() const { return sync_count_; }
  uint64_t recordCount() const { return record_count_; }
  uint64_t bytes() const { return bytes_; }

 private:
  EditJournal(std::string path, int fd, uint64_t bytes, const JournalOptions& options);
  void close();

  std::string path_;
  int fd_ = -1;
  JournalOptions options_;
  bool unsynced_ = false;
  std::chrono::steady_clock::time_point last_sync_;
  uint64_t sync_count_ = 0;
  uint64_t record_count_ = 0;
  uint64_t bytes_ = 0;  // file size after the last whole record
};

}  // namespace lps

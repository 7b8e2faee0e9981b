// The autosave journal: record round trip, torn tails at every byte, damaged records, the fsync
// interval, crash recovery through the document, and a child process killed with SIGKILL.

#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/EditJournal.h"
#include "model/annotation/JournalChecksum.h"
#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "tests/annotation/AnnotationFixtures.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

namespace fs = std::filesystem;
using test::L;
using test::TwentyPointScan;

LabelDiff diffOf(std::vector<PointLabelChange> changes) {
  LabelDiff d;
  for (const auto& c : changes) d.add(c);
  return d;
}

std::vector<JournalRecord> sampleRecords() {
  const auto m = Provenance::kManual, p = Provenance::kPredicted;
  return {
      {JournalRecordKind::kEdit, false, "Assign road",
       diffOf({{1, L(10, 1), L(40, 0), p, m}, {7, L(0, 0), L(40, 0), p, m}})},
      {JournalRecordKind::kEdit, true, "", diffOf({{2, L(10, 2), L(40, 0), p, m}})},
      {JournalRecordKind::kUndo, false, "Assign road", diffOf({{1, L(10, 1), L(40, 0), p, m}})},
      {JournalRecordKind::kRedo, false, std::string(300, 'x'),
       diffOf({{0, 5, 6, p, m}, {19, L(30, 65535), L(252, 7), m, Provenance::kUnlabelled}})},
  };
}

void expectSameRecord(const JournalRecord& a, const JournalRecord& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.merge_with_previous, b.merge_with_previous);
  EXPECT_EQ(a.name, b.name);
  EXPECT_TRUE(a.diff == b.diff);
}

std::string writeSampleJournal(const test::TempDir& dir, const JournalHeader& header) {
  const std::string path = dir.file(".000000.label.journal");
  auto journal = EditJournal::create(path, header);
  EXPECT_TRUE(journal) << journal.message();
  for (const auto& r : sampleRecords()) EXPECT_TRUE(journal->append(r));
  return path;
}

TEST(EditJournal, PathSitsBesideTheLabels) {
  EXPECT_EQ(journalPathFor("/d/sequences/00/labels/000123.label"),
            "/d/sequences/00/labels/.000123.label.journal");
}

TEST(EditJournal, RecordsRoundTrip) {
  test::TempDir dir;
  const JournalHeader header{"/data/velodyne/000000.bin", 20, 0x1234567890abcdefull};
  const std::string path = writeSampleJournal(dir, header);
  auto contents = EditJournal::read(path);
  ASSERT_TRUE(contents) << contents.message();
  EXPECT_EQ(contents->header.scan_path, header.scan_path);
  EXPECT_EQ(contents->header.point_count, 20u);
  EXPECT_EQ(contents->header.base_checksum, header.base_checksum);
  EXPECT_FALSE(contents->damaged_tail);
  EXPECT_EQ(contents->valid_bytes, fs::file_size(path));
  const auto expected = sampleRecords();
  ASSERT_EQ(contents->records.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    expectSameRecord(contents->records[i], expected[i]);
}

TEST(EditJournal, TruncationAtAnyByteKeepsTheWholeRecordsBeforeIt) {
  test::TempDir dir;
  const std::string path = writeSampleJournal(dir, {"scan.bin", 20, 99});
  const std::string bytes = *readWholeFile(path);
  const auto full = *EditJournal::read(path);
  ASSERT_EQ(full.record_ends.size(), 4u);
  for (std::size_t len = 0; len <= bytes.size(); ++len) {
    auto contents = EditJournal::parse(bytes.substr(0, len), "cut journal");
    if (len < full.header_bytes) {
      EXPECT_FALSE(contents) << "a torn header is no journal, length " << len;
      continue;
    }
    ASSERT_TRUE(contents) << contents.message();
    std::size_t whole = 0;
    while (whole < full.record_ends.size() && full.record_ends[whole] <= len) ++whole;
    ASSERT_EQ(contents->records.size(), whole) << "length " << len;
    const uint64_t expected_valid = whole == 0 ? full.header_bytes : full.record_ends[whole - 1];
    EXPECT_EQ(contents->valid_bytes, expected_valid);
    EXPECT_EQ(contents->damaged_tail, len != expected_valid) << "length " << len;
  }
}

TEST(EditJournal, DamagedRecordEndsTheValidPrefix) {
  test::TempDir dir;
  const std::string path = writeSampleJournal(dir, {"scan.bin", 20, 99});
  std::string bytes = *readWholeFile(path);
  const auto full = *EditJournal::read(path);
  bytes[full.record_ends[1] + 9] ^= 0x40;  // inside record 2's body
  test::writeRawFile(path, bytes.data(), bytes.size());
  auto contents = EditJournal::read(path);
  ASSERT_TRUE(contents);
  EXPECT_EQ(contents->records.size(), 2u);
  EXPECT_TRUE(contents->damaged_tail);
  EXPECT_NE(contents->tail_problem.find("checksum"), std::string::npos) << contents->tail_problem;

  bytes = *readWholeFile(path);
  bytes[10] ^= 0x01;  // header
  test::writeRawFile(path, bytes.data(), bytes.size());
  EXPECT_FALSE(EditJournal::read(path));
  test::writeRawFile(path, "not a journal", 13);
  EXPECT_FALSE(EditJournal::read(path));
}

TEST(EditJournal, RecordsPointingOutsideTheScanAreRejected) {
  test::TempDir dir;
  // Header says 5 points; the sample records touch point 7 in the first record.
  const std::string path = writeSampleJournal(dir, {"scan.bin", 5, 99});
  auto contents = EditJournal::read(path);
  ASSERT_TRUE(contents);
  EXPECT_TRUE(contents->records.empty());
  EXPECT_TRUE(contents->damaged_tail);
}

TEST(EditJournal, FsyncRunsAtMostOncePerInterval) {
  test::TempDir dir;
  const auto records = sampleRecords();
  auto slow = EditJournal::create(dir.file("slow"), {"s", 20, 0},
                                  JournalOptions().syncIntervalSeconds(3600));
  ASSERT_TRUE(slow);
  EXPECT_EQ(slow->syncCount(), 1u) << "the header is synced";
  for (int i = 0; i < 25; ++i) ASSERT_TRUE(slow->append(records[i % 4]));
  EXPECT_EQ(slow->syncCount(), 1u);
  EXPECT_EQ(slow->recordCount(), 25u);
  EXPECT_TRUE(slow->hasUnsyncedRecords());
  ASSERT_TRUE(slow->sync());
  EXPECT_EQ(slow->syncCount(), 2u);
  ASSERT_TRUE(slow->sync());
  EXPECT_EQ(slow->syncCount(), 2u) << "nothing new to sync";
  // Unsynced records are still in the file for any reader (they survive a killed process).
  EXPECT_EQ(EditJournal::read(dir.file("slow"))->records.size(), 25u);

  EXPECT_FALSE(slow->hasUnsyncedRecords());

  // An idle timer syncs what waits once the interval is over (on a clock the test advances).
  auto now = std::chrono::steady_clock::time_point() + std::chrono::hours(1);
  auto timed = EditJournal::create(
      dir.file("timed"), {"s", 20, 0},
      JournalOptions().syncIntervalSeconds(0.2).clockSource([&now] { return now; }));
  ASSERT_TRUE(timed);
  ASSERT_TRUE(timed->syncIfDue());
  EXPECT_EQ(timed->syncCount(), 1u) << "nothing waits";
  now += std::chrono::milliseconds(250);
  ASSERT_TRUE(timed->append(records[0]));  // the interval is over: synced at once
  EXPECT_FALSE(timed->hasUnsyncedRecords());
  EXPECT_EQ(timed->syncCount(), 2u);
  now += std::chrono::milliseconds(199);
  ASSERT_TRUE(timed->append(records[1]));  // within the interval of that sync: waits
  EXPECT_TRUE(timed->hasUnsyncedRecords());
  ASSERT_TRUE(timed->syncIfDue());
  EXPECT_TRUE(timed->hasUnsyncedRecords()) << "0.199 s after the last sync";
  EXPECT_EQ(timed->syncCount(), 2u);
  now += std::chrono::milliseconds(2);
  ASSERT_TRUE(timed->syncIfDue());
  EXPECT_FALSE(timed->hasUnsyncedRecords());
  EXPECT_EQ(timed->syncCount(), 3u);

  auto eager =
      EditJournal::create(dir.file("eager"), {"s", 20, 0}, JournalOptions().syncIntervalSeconds(0));
  ASSERT_TRUE(eager);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(eager->append(records[i % 4]));
  EXPECT_EQ(eager->syncCount(), 6u);
}

TEST(EditJournal, ResumeCutsOffTheDamagedTail) {
  test::TempDir dir;
  const std::string path = writeSampleJournal(dir, {"scan.bin", 20, 99});
  const auto full = *EditJournal::read(path);
  fs::resize_file(path, full.record_ends[2] + 5);  // torn fourth record
  auto torn = *EditJournal::read(path);
  ASSERT_EQ(torn.records.size(), 3u);
  auto resumed = EditJournal::resume(path, torn.valid_bytes);
  ASSERT_TRUE(resumed) << resumed.message();
  ASSERT_TRUE(resumed->append(sampleRecords()[0]));
  auto again = *EditJournal::read(path);
  EXPECT_FALSE(again.damaged_tail);
  ASSERT_EQ(again.records.size(), 4u);
  expectSameRecord(again.records[3], sampleRecords()[0]);
}

// --- recovery through the document -----------------------------------------------------------

struct ScanOnDisk {
  test::TempDir dir;
  std::string scan_path;
  std::string label_path;
  ScanOnDisk() {
    fs::create_directories(dir.file("velodyne"));
    fs::create_directories(dir.file("labels"));
    scan_path = dir.file("velodyne/000000.bin");
    label_path = dir.file("labels/000000.label");
    test::writeKittiBin(scan_path, TwentyPointScan::scan()->points);
    EXPECT_TRUE(writeLabelFile(label_path, PanopticLabels(TwentyPointScan::labels())));
  }
  AnnotationDocument open() const {
    auto doc = AnnotationDocument::open(scan_path, label_path, test::kittiSchema(),
                                        Provenance::kPredicted);
    if (!doc) {
      ADD_FAILURE() << doc.message();
      std::abort();
    }
    return std::move(*doc);
  }
};

struct Snapshot {
  std::vector<uint32_t> labels;
  std::vector<Provenance> provenance;
  std::size_t position;
  bool operator==(const Snapshot& o) const {
    return labels == o.labels && provenance == o.provenance && position == o.position;
  }
};
Snapshot snapshot(const AnnotationDocument& d) {
  return {d.labels().values(), d.provenance(), d.history().position()};
}

// Each step writes exactly one journal record; returns the state after each.
std::vector<Snapshot> editSession(AnnotationDocument& doc) {
  std::vector<Snapshot> after;
  auto ok = [&](bool done) {
    EXPECT_TRUE(done);
    after.push_back(snapshot(doc));
  };
  ok(bool(doc.assignClass({0, 1}, 48)));
  doc.beginStroke();
  ok(bool(doc.assignClass({2}, 48)));
  ok(bool(doc.assignClass({3, 18}, 48)));
  doc.endStroke();
  ok(bool(doc.createInstance({18, 19}, 30)));
  ok(doc.undo());
  ok(doc.undo());
  ok(doc.redo());
  ok(bool(doc.splitInstanceByConnectivity(InstanceRef{10, 1}, 1.f)));
  ok(bool(doc.setMoving({8, 9}, true)));
  ok(doc.undo());
  return after;
}

TEST(Recovery, CrashWithoutSavingRecoversTheLastSeenState) {
  ScanOnDisk disk;
  std::vector<Snapshot> states;
  std::vector<std::string> undo_names;
  {
    AnnotationDocument doc = disk.open();
    doc.enableAutosave(JournalOptions().syncIntervalSeconds(3600));
    states = editSession(doc);
    ASSERT_TRUE(doc.autosaveStatus()) << doc.autosaveStatus().message();
    EXPECT_TRUE(fs::exists(doc.journalPath()));
  }  // destroyed unsaved, as in a crash
  EXPECT_EQ(*readLabelFile(disk.label_path), PanopticLabels(TwentyPointScan::labels()))
      << "the label file itself is untouched";

  AnnotationDocument doc = disk.open();
  EXPECT_TRUE(doc.hasRecoverableJournal());
  std::vector<uint32_t> reported;
  doc.addObserver([&](const DocumentChange& c) { reported = c.points; });
  auto report = doc.recoverFromJournal();
  ASSERT_TRUE(report) << report.message();
  EXPECT_EQ(report->records_replayed, states.size());
  EXPECT_FALSE(report->damaged_tail);
  EXPECT_TRUE(snapshot(doc) == states.back());
  EXPECT_TRUE(doc.isDirty());
  EXPECT_FALSE(reported.empty());
  // The history came back too: undo down to the file's labels, redo up to the last edit.
  while (doc.undo()) {
  }
  EXPECT_EQ(doc.labels().values(), TwentyPointScan::labels());
  EXPECT_FALSE(doc.isDirty());
  while (doc.redo()) {
  }
  EXPECT_EQ(doc.labels().values(), states[states.size() - 2].labels);
}

TEST(Recovery, TornLastRecordIsIgnored) {
  ScanOnDisk disk;
  std::vector<Snapshot> states;
  std::string journal_path;
  {
    AnnotationDocument doc = disk.open();
    doc.enableAutosave();
    states = editSession(doc);
    journal_path = doc.journalPath();
  }
  const auto full = *EditJournal::read(journal_path);
  ASSERT_EQ(full.records.size(), states.size());
  fs::resize_file(journal_path, full.record_ends[full.record_ends.size() - 2] + 7);

  AnnotationDocument doc = disk.open();
  auto report = doc.recoverFromJournal();
  ASSERT_TRUE(report) << report.message();
  EXPECT_TRUE(report->damaged_tail);
  EXPECT_EQ(report->records_replayed, states.size() - 1);
  EXPECT_TRUE(snapshot(doc) == states[states.size() - 2]);

  // Editing goes on in the same journal; a second crash recovers both parts.
  ASSERT_TRUE(doc.assignClass({4}, 72));
  const Snapshot expected = snapshot(doc);
  { AnnotationDocument crashed = std::move(doc); }
  AnnotationDocument again = disk.open();
  auto second = again.recoverFromJournal();
  ASSERT_TRUE(second) << second.message();
  EXPECT_FALSE(second->damaged_tail);
  EXPECT_TRUE(snapshot(again) == expected);
}

TEST(Recovery, SaveRemovesTheJournalAndANewOneStartsFromTheSavedLabels) {
  ScanOnDisk disk;
  AnnotationDocument doc = disk.open();
  doc.enableAutosave();
  ASSERT_TRUE(doc.assignClass({0}, 48));
  ASSERT_TRUE(fs::exists(doc.journalPath()));
  ASSERT_TRUE(doc.save());
  EXPECT_FALSE(fs::exists(doc.journalPath()));
  EXPECT_FALSE(doc.isDirty());
  EXPECT_EQ(readLabelFile(disk.label_path)->values(), doc.labels().values());

  // After the save: undo an edit made before it, then edit; crash; recover onto the saved file.
  ASSERT_TRUE(doc.undo());
  ASSERT_TRUE(doc.assignClass({1, 2}, 72));
  const auto expected = doc.labels().values();
  { AnnotationDocument crashed = std::move(doc); }
  AnnotationDocument reopened = disk.open();
  ASSERT_TRUE(reopened.hasRecoverableJournal());
  auto report = reopened.recoverFromJournal();
  ASSERT_TRUE(report) << report.message();
  EXPECT_EQ(reopened.labels().values(), expected);
  // Provenance is not in .label files: the journal brings back what the user had set.
  EXPECT_EQ(reopened.provenance()[1], Provenance::kManual);
  EXPECT_EQ(reopened.provenance()[0], Provenance::kPredicted) << "undone back to the loaded one";
  // The undo of the pre-save step came back as an undoable step of its own.
  EXPECT_EQ(reopened.history().size(), 2u);
  reopened.undo();
  reopened.undo();
  EXPECT_EQ(reopened.labels().values(), readLabelFile(disk.label_path)->values());
}

TEST(Recovery, JournalOfOtherLabelsIsRefused) {
  ScanOnDisk disk;
  {
    AnnotationDocument doc = disk.open();
    doc.enableAutosave();
    ASSERT_TRUE(doc.assignClass({0}, 48));
  }
  // Someone replaced the label file after the crash.
  ASSERT_TRUE(writeLabelFile(disk.label_path, PanopticLabels(20, L(40, 0))));
  AnnotationDocument doc = disk.open();
  EXPECT_FALSE(doc.hasRecoverableJournal());
  auto report = doc.recoverFromJournal();
  ASSERT_FALSE(report);
  EXPECT_NE(report.message().find("other labels"), std::string::npos) << report.message();
  EXPECT_EQ(doc.labels(), PanopticLabels(20, L(40, 0)));
  EXPECT_TRUE(doc.discardJournal());
  EXPECT_FALSE(fs::exists(doc.journalPath()));
}

TEST(Recovery, RecordThatDoesNotFitTheLabelsEndsTheReplay) {
  ScanOnDisk disk;
  AnnotationDocument doc = disk.open();
  const auto m = Provenance::kManual, p = Provenance::kPredicted;
  {
    auto journal = EditJournal::create(
        doc.journalPath(),
        {disk.scan_path, 20, labelsChecksum(PanopticLabels(TwentyPointScan::labels()))});
    ASSERT_TRUE(journal);
    // Fits: road point 0 becomes sidewalk. Does not fit: point 1 is road, not car.
    ASSERT_TRUE(journal->append(
        {JournalRecordKind::kEdit, false, "ok", diffOf({{0, L(40, 0), L(48, 0), p, m}})}));
    ASSERT_TRUE(journal->append(
        {JournalRecordKind::kEdit, false, "bad", diffOf({{1, L(10, 1), L(48, 0), p, m}})}));
    ASSERT_TRUE(journal->append(
        {JournalRecordKind::kEdit, false, "after", diffOf({{2, L(40, 0), L(48, 0), p, m}})}));
  }
  auto report = doc.recoverFromJournal();
  ASSERT_TRUE(report) << report.message();
  EXPECT_EQ(report->records_replayed, 1u);
  EXPECT_EQ(report->points_touched, 1u);
  EXPECT_TRUE(report->damaged_tail);
  EXPECT_EQ(doc.labels().values(), test::withChanges(TwentyPointScan::labels(), {{0, L(48, 0)}}));
  // The records from the misfit on are cut off, and journalling goes on behind the good one.
  ASSERT_TRUE(doc.assignClass({3}, 72));
  auto contents = EditJournal::read(doc.journalPath());
  ASSERT_TRUE(contents);
  EXPECT_FALSE(contents->damaged_tail);
  ASSERT_EQ(contents->records.size(), 2u);
  EXPECT_EQ(contents->records[0].name, "ok");
}

TEST(Recovery, LargeJournalIsCompactedAndStillRecovers) {
  ScanOnDisk disk;
  Snapshot last;
  std::string journal_path;
  uint64_t largest = 0;
  {
    AnnotationDocument doc = disk.open();
    doc.enableAutosave(JournalOptions().compactAboveBytes(700));
    journal_path = doc.journalPath();
    const uint32_t classes[] = {48, 72, 50, 40};
    for (int k = 0; k < 60; ++k) {
      const uint32_t a = static_cast<uint32_t>(k % 20), b = static_cast<uint32_t>((k * 7) % 20);
      ASSERT_TRUE(doc.assignClass({a, b}, classes[k % 4]));
      if (k % 5 == 4) doc.undo();
      largest = std::max<uint64_t>(largest, fs::file_size(journal_path));
    }
    ASSERT_TRUE(doc.autosaveStatus()) << doc.autosaveStatus().message();
    last = snapshot(doc);
  }
  // Bounded: the threshold plus one record (a 20-point diff is under 400 bytes).
  EXPECT_LE(largest, 700u + 400u);
  auto contents = EditJournal::read(journal_path);
  ASSERT_TRUE(contents);
  ASSERT_FALSE(contents->records.empty());
  EXPECT_EQ(contents->records.front().name, "Autosaved edits");

  AnnotationDocument doc = disk.open();
  auto report = doc.recoverFromJournal();
  ASSERT_TRUE(report) << report.message();
  EXPECT_FALSE(report->damaged_tail);
  EXPECT_EQ(doc.labels().values(), last.labels);
  EXPECT_EQ(doc.provenance(), last.provenance);
  while (doc.undo()) {
  }
  EXPECT_EQ(doc.labels().values(), TwentyPointScan::labels()) << "the compacted step undoes too";
}

TEST(Recovery, OnlyBeforeEditing) {
  ScanOnDisk disk;
  {
    AnnotationDocument doc = disk.open();
    doc.enableAutosave();
    ASSERT_TRUE(doc.assignClass({0}, 48));
  }
  AnnotationDocument doc = disk.open();
  ASSERT_TRUE(doc.assignClass({5}, 48));
  EXPECT_FALSE(doc.recoverFromJournal());
}

// --- a real crash: SIGKILL of a child process ------------------------------------------------

// The child's session: edits, flushes the journal, edits once more (written, not fsynced).
bool childSession(AnnotationDocument& doc) {
  bool ok = bool(doc.assignClass({0, 1, 2}, 48));
  ok = ok && bool(doc.createInstance({18, 19}, 31));
  doc.beginStroke();
  ok = ok && bool(doc.assignClass({3}, 72)) && bool(doc.assignClass({4}, 72));
  doc.endStroke();
  ok = ok && doc.undo() && bool(doc.mergeInstances({InstanceRef{10, 2}, InstanceRef{252, 3}}));
  ok = ok && bool(doc.flushAutosave());
  ok = ok && bool(doc.splitInstanceByPlane(InstanceRef{10, 1}, SplitPlane{1, 0, 0, -15}));
  return ok && bool(doc.autosaveStatus());
}

TEST(Recovery, ChildKilledWithSigkillLosesNoEdit) {
  ScanOnDisk disk;
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(pipe_fds[0]);
    auto doc = AnnotationDocument::open(disk.scan_path, disk.label_path, test::kittiSchema(),
                                        Provenance::kPredicted);
    char status = 'E';
    if (doc) {
      doc->enableAutosave(JournalOptions().syncIntervalSeconds(3600));
      if (childSession(*doc)) status = 'K';
    }
    if (::write(pipe_fds[1], &status, 1) != 1) ::_exit(3);
    for (;;) ::pause();  // waiting to be killed, the document never saved
  }
  ::close(pipe_fds[1]);
  pollfd ready{pipe_fds[0], POLLIN, 0};
  char status = 0;
  const bool signalled = ::poll(&ready, 1, 30000) == 1 && ::read(pipe_fds[0], &status, 1) == 1;
  ::close(pipe_fds[0]);
  ::kill(pid, SIGKILL);
  int wait_status = 0;
  ASSERT_EQ(::waitpid(pid, &wait_status, 0), pid);
  ASSERT_TRUE(signalled) << "child did not report";
  ASSERT_EQ(status, 'K') << "child's edits failed";
  ASSERT_TRUE(WIFSIGNALED(wait_status));
  EXPECT_EQ(WTERMSIG(wait_status), SIGKILL);

  // The same session in this process, without journal, gives the expected labels.
  AnnotationDocument reference = disk.open();
  ASSERT_TRUE(childSession(reference));

  AnnotationDocument doc = disk.open();
  ASSERT_TRUE(doc.hasRecoverableJournal());
  auto report = doc.recoverFromJournal();
  ASSERT_TRUE(report) << report.message();
  EXPECT_FALSE(report->damaged_tail);
  EXPECT_EQ(doc.labels(), reference.labels());
  EXPECT_EQ(doc.provenance(), reference.provenance());
  EXPECT_EQ(doc.history().position(), reference.history().position());
  EXPECT_EQ(doc.undoName(), reference.undoName());
}

}  // namespace
}  // namespace lps

// A save never replaces a label file that changed on disk since the document read or last wrote
// it (another window or program saved it meanwhile) unless asked to overwrite; rewriting the same
// bytes, or the document's own saves, are no change. Keep theirs reloads the file as one undo
// step.

#include <gtest/gtest.h>

#include <filesystem>

#include "model/annotation/AnnotationDocument.h"
#include "model/io/LabelFile.h"
#include "tests/annotation/AnnotationFixtures.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

namespace fs = std::filesystem;
using test::L;
using test::TwentyPointScan;

using Dataset = test::TwentyPointScanOnDisk;

// What another writer puts into the file: every point vegetation.
PanopticLabels theirLabels() { return PanopticLabels(std::vector<uint32_t>(20, L(70, 0))); }

TEST(DocumentDiskChanges, AFileWrittenElsewhereIsNotOverwrittenWithoutAsking) {
  Dataset data;
  auto doc = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  ASSERT_TRUE(doc) << doc.message();
  ASSERT_TRUE(doc->assignClass({3}, 72));
  EXPECT_FALSE(*doc->labelFileChangedOnDisk());
  ASSERT_TRUE(writeLabelFile(data.label_path, theirLabels()));
  EXPECT_TRUE(*doc->labelFileChangedOnDisk());

  const Status refused = doc->save();
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.message().find("changed on disk"), std::string::npos) << refused.message();
  EXPECT_NE(refused.message().find(data.label_path), std::string::npos) << refused.message();
  EXPECT_EQ(readLabelFile(data.label_path, 20)->values(), theirLabels().values());
  EXPECT_TRUE(doc->isDirty());  // the edits are kept
  EXPECT_EQ(doc->labels().raw(3), L(72, 0));

  ASSERT_TRUE(doc->save(AnnotationDocument::OnDiskChange::kOverwrite));
  EXPECT_EQ(readLabelFile(data.label_path, 20)->values(),
            test::withChanges(TwentyPointScan::labels(), {{3, L(72, 0)}}));
  // Its own save is no change: the next save goes through.
  EXPECT_FALSE(*doc->labelFileChangedOnDisk());
  ASSERT_TRUE(doc->assignClass({4}, 72));
  EXPECT_TRUE(doc->save());
}

TEST(DocumentDiskChanges, TheSameBytesWrittenAgainAreNoChange) {
  Dataset data;
  auto doc = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  ASSERT_TRUE(doc);
  ASSERT_TRUE(doc->assignClass({3}, 72));
  // A new file (new modification time) with the very same labels.
  ASSERT_TRUE(writeLabelFile(data.label_path, PanopticLabels(TwentyPointScan::labels())));
  EXPECT_FALSE(*doc->labelFileChangedOnDisk());
  EXPECT_TRUE(doc->save());
}

TEST(DocumentDiskChanges, AFileCreatedOrRemovedSinceOpeningIsAChange) {
  Dataset data;
  fs::remove(data.label_path);
  auto doc = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  ASSERT_TRUE(doc);
  ASSERT_TRUE(doc->assignClass({0}, 40));
  EXPECT_FALSE(*doc->labelFileChangedOnDisk());
  ASSERT_TRUE(writeLabelFile(data.label_path, theirLabels()));
  EXPECT_FALSE(doc->save());
  EXPECT_EQ(readLabelFile(data.label_path, 20)->values(), theirLabels().values());

  Dataset other;
  auto opened = AnnotationDocument::open(other.scan_path, other.label_path, test::kittiSchema());
  ASSERT_TRUE(opened);
  fs::remove(other.label_path);
  EXPECT_TRUE(*opened->labelFileChangedOnDisk());
}

TEST(DocumentDiskChanges, LabelsReadEarlierThanTheFileOnDiskMakeItAChange) {
  // A cached scan still holds the labels read before another window saved the file.
  Dataset data;
  const PanopticLabels read_before(TwentyPointScan::labels());
  ASSERT_TRUE(writeLabelFile(data.label_path, theirLabels()));
  auto doc = AnnotationDocument::create(TwentyPointScan::scan(), read_before, test::kittiSchema(),
                                        data.label_path);
  ASSERT_TRUE(doc);
  EXPECT_FALSE(*doc->labelFileChangedOnDisk());  // the file itself has not moved since create
  doc->noteLabelsWereRead(read_before);
  EXPECT_TRUE(*doc->labelFileChangedOnDisk());
  ASSERT_TRUE(doc->assignClass({1}, 50));
  EXPECT_FALSE(doc->save());
  EXPECT_EQ(readLabelFile(data.label_path, 20)->values(), theirLabels().values());

  // Labels that are what the file holds change nothing.
  auto fresh = AnnotationDocument::create(TwentyPointScan::scan(), theirLabels(),
                                          test::kittiSchema(), data.label_path);
  ASSERT_TRUE(fresh);
  fresh->noteLabelsWereRead(theirLabels());
  EXPECT_FALSE(*fresh->labelFileChangedOnDisk());
}

// Keep theirs: the file's labels, point by point, as one undo step; the document is clean with
// that file (a save writes nothing new, a change after it is asked about again), the journal of
// the dropped edits is gone, and undo brings the edits back as unsaved edits.
TEST(DocumentDiskChanges, KeepTheirsTakesTheFileAsOneUndoStep) {
  Dataset data;
  auto doc = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  ASSERT_TRUE(doc) << doc.message();
  doc->enableAutosave();
  ASSERT_TRUE(doc->assignClass({3, 4}, 72));
  ASSERT_TRUE(doc->assignClass({18}, 40));
  ASSERT_TRUE(doc->flushAutosave());
  ASSERT_TRUE(fs::exists(doc->journalPath()));
  const std::vector<uint32_t> mine = doc->labels().values();
  // Theirs: every point vegetation but point 0, which they made a road.
  PanopticLabels theirs = theirLabels();
  theirs.set(0, L(40, 0));
  ASSERT_TRUE(writeLabelFile(data.label_path, theirs));
  std::vector<DocumentChange> changes;
  doc->addObserver([&changes](const DocumentChange& c) { changes.push_back(c); });

  ASSERT_TRUE(doc->keepLabelsOnDisk());
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(doc->labels().raw(i), theirs.raw(i)) << "point " << i;
    // No provenance file beside theirs: a point with a class counts as ground truth.
    EXPECT_EQ(doc->provenance()[i], Provenance::kGroundTruth) << "point " << i;
  }
  EXPECT_FALSE(doc->isDirty());
  EXPECT_FALSE(*doc->labelFileChangedOnDisk());
  EXPECT_FALSE(fs::exists(doc->journalPath()));
  EXPECT_EQ(doc->undoName(), kKeepLabelsOnDiskStep);
  // The views hear of every point whose label changed: all but point 0 (road in both).
  ASSERT_EQ(changes.size(), 1u);
  std::vector<uint32_t> expected_points;
  for (uint32_t i = 0; i < 20; ++i) {
    if (mine[i] != theirs.raw(i)) expected_points.push_back(i);
  }
  EXPECT_EQ(changes[0].points, expected_points);
  EXPECT_FALSE(changes[0].dirty);

  // Undo: the edits again, unsaved; redo: theirs, clean.
  ASSERT_TRUE(doc->undo());
  EXPECT_EQ(doc->labels().values(), mine);
  EXPECT_TRUE(doc->isDirty());
  ASSERT_TRUE(doc->redo());
  EXPECT_EQ(doc->labels().values(), theirs.values());
  EXPECT_FALSE(doc->isDirty());

  // Another save of theirs after that is a change again.
  ASSERT_TRUE(doc->assignClass({5}, 72));
  ASSERT_TRUE(writeLabelFile(data.label_path, theirLabels()));
  EXPECT_FALSE(doc->save());
  EXPECT_EQ(readLabelFile(data.label_path, 20)->values(), theirLabels().values());
}

TEST(DocumentDiskChanges, KeepTheirsOfARemovedFileUnlabelsAndARefusalChangesNothing) {
  Dataset data;
  auto doc = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  ASSERT_TRUE(doc);
  ASSERT_TRUE(doc->assignClass({3}, 72));
  fs::remove(data.label_path);
  ASSERT_TRUE(doc->keepLabelsOnDisk());
  EXPECT_EQ(doc->labels().values(), std::vector<uint32_t>(20, 0u));
  EXPECT_FALSE(doc->isDirty());

  // Read-only (another process holds the scan): refused, nothing changes.
  ASSERT_TRUE(writeLabelFile(data.label_path, theirLabels()));
  doc->setReadOnly("held by alice");
  const uint64_t revision = doc->revision();
  const Status refused = doc->keepLabelsOnDisk();
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.message(), "held by alice");
  EXPECT_EQ(doc->revision(), revision);
  EXPECT_EQ(doc->labels().values(), std::vector<uint32_t>(20, 0u));
}

}  // namespace
}  // namespace lps

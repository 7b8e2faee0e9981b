// A save never replaces a label file that changed on disk since the document read or last wrote
// it (another window or program saved it meanwhile) unless asked to overwrite; rewriting the same
// bytes, or the document's own saves, are no change.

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

}  // namespace
}  // namespace lps

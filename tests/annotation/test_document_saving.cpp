// Saving: atomic write with backup, dirty state, save-as, and a read-only folder that must report
// an error and lose nothing.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "model/annotation/AnnotationDocument.h"
#include "model/io/LabelFile.h"
#include "tests/annotation/AnnotationFixtures.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

namespace fs = std::filesystem;
using test::L;
using test::TwentyPointScan;

using Dataset = test::TwentyPointScanOnDisk;

TEST(DocumentSaving, SaveWritesTheLabelsAndKeepsTheOldFileAsBackup) {
  Dataset data;
  auto doc = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  ASSERT_TRUE(doc) << doc.message();
  EXPECT_EQ(doc->provenance()[0], Provenance::kGroundTruth);
  EXPECT_EQ(doc->provenance()[18], Provenance::kUnlabelled);
  int saved_notices = 0;
  doc->addObserver([&](const DocumentChange& c) {
    if (c.kind == DocumentChange::Kind::kSaved) {
      ++saved_notices;
      EXPECT_FALSE(c.dirty);
    }
  });
  ASSERT_TRUE(doc->assignClass({0, 19}, 72));
  ASSERT_TRUE(doc->isDirty());
  ASSERT_TRUE(doc->save());
  EXPECT_FALSE(doc->isDirty());
  EXPECT_EQ(saved_notices, 1);
  const auto expected =
      test::withChanges(TwentyPointScan::labels(), {{0, L(72, 0)}, {19, L(72, 0)}});
  EXPECT_EQ(readLabelFile(data.label_path, 20)->values(), expected);
  EXPECT_EQ(readLabelFile(data.label_path + ".bak", 20)->values(), TwentyPointScan::labels());
  // Undo past the save makes the document dirty again; redo returns to the saved state.
  doc->undo();
  EXPECT_TRUE(doc->isDirty());
  doc->redo();
  EXPECT_FALSE(doc->isDirty());
}

TEST(DocumentSaving, SaveAsMovesTheDocumentToTheNewPath) {
  Dataset data;
  auto doc = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  ASSERT_TRUE(doc);
  ASSERT_TRUE(doc->assignClass({1}, 50));
  fs::create_directories(data.dir.file("export/labels"));
  const std::string other = data.dir.file("export/labels/000000.label");
  ASSERT_TRUE(doc->saveAs(other));
  EXPECT_EQ(doc->labelPath(), other);
  EXPECT_EQ(readLabelFile(other)->values(), doc->labels().values());
  EXPECT_EQ(readLabelFile(data.label_path)->values(), TwentyPointScan::labels());
  EXPECT_FALSE(doc->saveAs(data.dir.file("missing/folder/000000.label")));
  EXPECT_FALSE(doc->isDirty());
}

TEST(DocumentSaving, WriteCopyLeavesTheDocumentAsItWas) {
  Dataset data;
  auto doc = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  ASSERT_TRUE(doc);
  ASSERT_TRUE(doc->assignClass({1}, 50));
  const std::string copy = data.dir.file("labels/000000.mine.label");
  ASSERT_TRUE(doc->writeCopy(copy));
  EXPECT_EQ(readLabelFile(copy)->values(), doc->labels().values());
  EXPECT_EQ(doc->labelPath(), data.label_path);
  EXPECT_TRUE(doc->isDirty());
  EXPECT_EQ(readLabelFile(data.label_path)->values(), TwentyPointScan::labels());
}

// Discard of a shared document: back to the saved labels through the history (each step
// notified), whichever side of the save the history stands on; refused, changing nothing, once a
// new edit after an undo past the save dropped the saved state.
TEST(DocumentSaving, RevertToSavedGoesBackToTheLabelsOnDisk) {
  Dataset data;
  auto doc = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  ASSERT_TRUE(doc);
  int notices = 0;
  doc->addObserver([&](const DocumentChange& c) { notices += !c.points.empty(); });
  ASSERT_TRUE(doc->assignClass({1}, 50));
  ASSERT_TRUE(doc->save());
  const std::vector<uint32_t> saved = doc->labels().values();
  ASSERT_TRUE(doc->assignClass({2}, 50));
  ASSERT_TRUE(doc->assignClass({3}, 50));
  notices = 0;
  ASSERT_TRUE(doc->revertToSaved());
  EXPECT_EQ(doc->labels().values(), saved);
  EXPECT_FALSE(doc->isDirty());
  EXPECT_EQ(notices, 2);
  // Behind the save: redo forward to it.
  ASSERT_TRUE(doc->undo());
  ASSERT_TRUE(doc->revertToSaved());
  EXPECT_EQ(doc->labels().values(), saved);
  // Unreachable: undo past the save, then a new edit.
  ASSERT_TRUE(doc->undo());
  ASSERT_TRUE(doc->assignClass({4}, 50));
  const std::vector<uint32_t> edited = doc->labels().values();
  EXPECT_FALSE(doc->revertToSaved());
  EXPECT_EQ(doc->labels().values(), edited);
}

TEST(DocumentSaving, OpeningWithoutLabelsStartsUnlabelled) {
  Dataset data;
  const std::string fresh = data.dir.file("labels/000001.label");
  auto doc = AnnotationDocument::open(data.scan_path, fresh, test::kittiSchema());
  ASSERT_TRUE(doc) << doc.message();
  EXPECT_EQ(doc->labels(), PanopticLabels(20, 0));
  EXPECT_EQ(doc->provenance(), std::vector<Provenance>(20, Provenance::kUnlabelled));
  ASSERT_TRUE(doc->assignClass({3}, 40));
  ASSERT_TRUE(doc->save());
  EXPECT_EQ(readLabelFile(fresh)->raw(3), L(40, 0));
}

TEST(DocumentSaving, MismatchedInputsAreErrors) {
  Dataset data;
  ASSERT_TRUE(writeLabelFile(data.label_path, PanopticLabels(19, 0)));
  auto doc = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  ASSERT_FALSE(doc);
  EXPECT_NE(doc.message().find("19 labels"), std::string::npos) << doc.message();
  EXPECT_FALSE(
      AnnotationDocument::open(data.dir.file("nope.bin"), data.label_path, test::kittiSchema()));
  EXPECT_FALSE(AnnotationDocument::create(nullptr, PanopticLabels(), test::kittiSchema(), ""));
  EXPECT_FALSE(AnnotationDocument::create(TwentyPointScan::scan(), PanopticLabels(20),
                                          test::kittiSchema(), "", std::vector<Provenance>(3)));
}

TEST(DocumentSaving, AutosaveWithoutALabelPathReportsButEditsWork) {
  auto doc = TwentyPointScan::document("");
  doc.enableAutosave();
  ASSERT_TRUE(doc.assignClass({0}, 48));
  EXPECT_EQ(doc.labels().raw(0), L(48, 0));
  EXPECT_FALSE(doc.autosaveStatus());
  EXPECT_EQ(doc.journal(), nullptr);
  EXPECT_FALSE(doc.save()) << "nowhere to save to";
  EXPECT_TRUE(doc.isDirty());
}

// Exit codes of the read-only check (0 = all as expected).
int saveIntoReadOnlyFolder(const Dataset& data, const std::string& rescue_path) {
  auto doc = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  if (!doc) return 10;
  doc->enableAutosave();
  if (!doc->assignClass({0, 1, 2}, 72)) return 11;
  const auto edited = doc->labels();
  const Status saved = doc->save();
  if (saved) return 12;                                                       // must fail
  if (saved.message().find(data.label_path) == std::string::npos) return 13;  // names the file
  if (!doc->isDirty() || doc->labels() != edited) return 14;  // the edits are still there
  if (doc->autosaveStatus()) return 15;      // the journal could not be written either: reported
  if (!doc->saveAs(rescue_path)) return 16;  // and can be saved elsewhere
  if (doc->isDirty()) return 17;
  return 0;
}

TEST(DocumentSaving, ReadOnlyFolderReportsAnErrorAndLosesNothing) {
  Dataset data;
  const std::string rescue_folder = data.dir.file("rescue");
  fs::create_directories(rescue_folder);
  ::chmod(rescue_folder.c_str(), 0777);
  ::chmod(data.dir.path().c_str(), 0755);
  ::chmod(data.label_folder.c_str(), 0555);
  const std::string rescue = rescue_folder + "/000000.label";
  int result = -1;
  if (::geteuid() == 0) {
    // Root writes anywhere; run the check as "nobody", for whom 0555 means read-only.
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(20);
      ::_exit(saveIntoReadOnlyFolder(data, rescue));
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    result = WEXITSTATUS(status);
  } else {
    result = saveIntoReadOnlyFolder(data, rescue);
  }
  EXPECT_EQ(result, 0) << "see saveIntoReadOnlyFolder for the failed check";
  ::chmod(data.label_folder.c_str(), 0755);
  // The old file is intact and no temporary file was left behind.
  EXPECT_EQ(readLabelFile(data.label_path)->values(), TwentyPointScan::labels());
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(data.label_folder)) {
    names.push_back(e.path().filename().string());
  }
  EXPECT_EQ(names, (std::vector<std::string>{"000000.label"}));
  EXPECT_EQ(readLabelFile(rescue)->raw(0), L(72, 0));
}

}  // namespace
}  // namespace lps

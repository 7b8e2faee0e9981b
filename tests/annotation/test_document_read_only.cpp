// A read-only document (another process holds the scan's lock) refuses every edit, undo, redo
// and journal recovery with the reason as the message, and changes nothing; cleared, it edits.

#include <gtest/gtest.h>

#include "model/annotation/AnnotationDocument.h"
#include "tests/annotation/AnnotationFixtures.h"

namespace lps {
namespace {

using test::TwentyPointScan;

const std::string kReason = "Read-only: 00/000001 is being edited by alice on host-a (pid 7)";

// Every edit operation of the document, each on points or instances that make it valid.
std::vector<std::pair<std::string, std::function<Status(AnnotationDocument&)>>> everyEdit() {
  const InstanceRef car1{10, 1}, car2{10, 2};
  return {
      {"assignClass",
       [](AnnotationDocument& d) {
         return d.assignClass({0, 1}, 48);
       }},
      {"createInstance",
       [](AnnotationDocument& d) {
         return d.createInstance({0, 1}, 10).status();
       }},
      {"addToInstance", [=](AnnotationDocument& d) { return d.addToInstance({0}, car1); }},
      {"removeFromInstance",
       [=](AnnotationDocument& d) { return d.removeFromInstance({5}, car1); }},
      {"setInstanceId",
       [](AnnotationDocument& d) {
         return d.setInstanceId({10, 11}, 7);
       }},
      {"adoptLabels",
       [](AnnotationDocument& d) {
         return d.adoptLabels({0}, {test::L(48, 0)}, Provenance::kPredicted, "adopt");
       }},
      {"mergeInstances",
       [=](AnnotationDocument& d) {
         return d.mergeInstances({car1, car2});
       }},
      {"splitInstanceByConnectivity",
       [=](AnnotationDocument& d) { return d.splitInstanceByConnectivity(car1, 1.f).status(); }},
      {"splitInstanceByPlane",
       [=](AnnotationDocument& d) {
         return d.splitInstanceByPlane(car1, SplitPlane{1.f, 0.f, 0.f, -15.f}).status();
       }},
      {"deleteInstance", [=](AnnotationDocument& d) { return d.deleteInstance(car2); }},
      {"relabelClass", [](AnnotationDocument& d) { return d.relabelClass(40, 48); }},
      {"setMoving", [](AnnotationDocument& d) { return d.setMoving({10}, true); }},
  };
}

TEST(DocumentReadOnly, EveryEditIsRefusedWithTheReasonAndChangesNothing) {
  for (const auto& [name, edit] : everyEdit()) {
    auto doc = TwentyPointScan::document();
    int notified = 0;
    doc.addObserver([&](const DocumentChange&) { ++notified; });
    doc.setReadOnly(kReason);
    EXPECT_TRUE(doc.isReadOnly());
    const Status refused = edit(doc);
    EXPECT_FALSE(refused) << name;
    EXPECT_EQ(refused.message(), kReason) << name;
    EXPECT_EQ(doc.labels().values(), TwentyPointScan::labels()) << name;
    EXPECT_EQ(doc.revision(), 0u) << name;
    EXPECT_FALSE(doc.isDirty()) << name;
    EXPECT_EQ(notified, 0) << name;
    // The same edit goes through once the lock is ours: it was valid, only refused.
    doc.setReadOnly("");
    EXPECT_TRUE(edit(doc)) << name;
    EXPECT_NE(doc.labels().values(), TwentyPointScan::labels()) << name;
  }
}

TEST(DocumentReadOnly, UndoRedoAndRecoveryAreRefused) {
  test::TwentyPointScanOnDisk files;
  auto opened = AnnotationDocument::open(files.scan_path, files.label_path, test::kittiSchema());
  ASSERT_TRUE(opened.isOk()) << opened.message();
  AnnotationDocument doc = std::move(*opened);
  ASSERT_TRUE(doc.assignClass({0}, 48));
  ASSERT_TRUE(doc.assignClass({1}, 48));
  ASSERT_TRUE(doc.undo());
  const std::vector<uint32_t> before = doc.labels().values();
  // Edits while the lock was lost (the heartbeat failed): kept, but frozen.
  doc.setReadOnly(kReason);
  EXPECT_FALSE(doc.undo());
  EXPECT_FALSE(doc.redo());
  EXPECT_EQ(doc.labels().values(), before);
  EXPECT_TRUE(doc.canUndo());
  EXPECT_TRUE(doc.canRedo());
  doc.setReadOnly("");
  EXPECT_TRUE(doc.undo());

  // A journal left by an earlier session is not replayed into a read-only document.
  {
    auto writer = AnnotationDocument::open(files.scan_path, files.label_path, test::kittiSchema());
    ASSERT_TRUE(writer.isOk());
    writer->enableAutosave();
    ASSERT_TRUE(writer->assignClass({2, 3}, 48));
    ASSERT_TRUE(writer->flushAutosave());
  }
  auto later = AnnotationDocument::open(files.scan_path, files.label_path, test::kittiSchema());
  ASSERT_TRUE(later.isOk());
  ASSERT_TRUE(later->hasRecoverableJournal());
  later->setReadOnly(kReason);
  auto recovery = later->recoverFromJournal();
  ASSERT_FALSE(recovery);
  EXPECT_EQ(recovery.message(), kReason);
  EXPECT_EQ(later->labels().values(), TwentyPointScan::labels());
  EXPECT_TRUE(later->hasRecoverableJournal());  // left for when the lock is ours
  later->setReadOnly("");
  auto replayed = later->recoverFromJournal();
  ASSERT_TRUE(replayed.isOk()) << replayed.message();
  EXPECT_EQ(later->labels().raw(2), test::L(48, 0));
}

}  // namespace
}  // namespace lps

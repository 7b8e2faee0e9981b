// One document per label file (issue 19 item 1): the registry hands the document a window holds
// to every other window that opens the same file (by canonical path), forgets it when no window
// holds it, refuses a scan of another size, and tells listeners of every change with its path.

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "model/annotation/AnnotationRegistry.h"
#include "tests/annotation/AnnotationFixtures.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

using test::TwentyPointScan;

std::shared_ptr<AnnotationDocument> sharedDocument(const std::string& label_path) {
  return std::make_shared<AnnotationDocument>(TwentyPointScan::document(label_path));
}

TEST(AnnotationRegistry, TheSameLabelFileGetsTheSameDocument) {
  test::TempDir dir;
  AnnotationRegistry registry;
  const std::string path = dir.file("labels/000000.label");
  auto first = registry.adopt(sharedDocument(path));
  ASSERT_TRUE(first) << first.message();
  // Another spelling of the same file, and a second window's own copy of the labels.
  auto second = registry.adopt(sharedDocument(dir.file("labels/../labels/./000000.label")));
  ASSERT_TRUE(second) << second.message();
  EXPECT_EQ(first->get(), second->get());
  ASSERT_TRUE((*second)->assignClass({0, 1}, 72));
  EXPECT_EQ((*first)->labels().semantic(0), 72u);  // an edit in one window is the other's
  EXPECT_EQ(registry.size(), 1u);

  auto other = registry.adopt(sharedDocument(dir.file("labels/000001.label")));
  ASSERT_TRUE(other);
  EXPECT_NE(other->get(), first->get());
  EXPECT_EQ(registry.size(), 2u);
}

TEST(AnnotationRegistry, ADocumentNoWindowHoldsIsForgotten) {
  test::TempDir dir;
  AnnotationRegistry registry;
  const std::string path = dir.file("000000.label");
  {
    auto held = registry.adopt(sharedDocument(path));
    ASSERT_TRUE(held);
    EXPECT_NE(registry.find(path), nullptr);
  }
  EXPECT_EQ(registry.find(path), nullptr);
  EXPECT_EQ(registry.size(), 0u);
  int made = 0;
  auto acquired = registry.acquire(path, 20, [&]() -> Result<AnnotationDocument> {
    ++made;
    return TwentyPointScan::document(path);
  });
  ASSERT_TRUE(acquired) << acquired.message();
  auto again = registry.acquire(path, 20, [&]() -> Result<AnnotationDocument> {
    ++made;
    return TwentyPointScan::document(path);
  });
  ASSERT_TRUE(again);
  EXPECT_EQ(made, 1) << "the held document is handed out, not made again";
  EXPECT_EQ(acquired->get(), again->get());
}

TEST(AnnotationRegistry, AScanOfAnotherSizeIsRefused) {
  test::TempDir dir;
  AnnotationRegistry registry;
  const std::string path = dir.file("000000.label");
  auto held = registry.adopt(sharedDocument(path));
  ASSERT_TRUE(held);
  auto refused = registry.acquire(
      path, 21, [&]() -> Result<AnnotationDocument> { return TwentyPointScan::document(path); });
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.message().find("not the same scan"), std::string::npos) << refused.message();
}

TEST(AnnotationRegistry, ListenersHearEveryChangeWithTheLabelPath) {
  test::TempDir dir;
  AnnotationRegistry registry;
  const std::string path = dir.file("000000.label");
  std::vector<std::pair<std::string, DocumentChange::Kind>> heard;
  const int id = registry.addListener([&](const std::string& p, const DocumentChange& change) {
    heard.emplace_back(p, change.kind);
  });
  auto doc = registry.adopt(sharedDocument(path));
  ASSERT_TRUE(doc);
  ASSERT_TRUE((*doc)->assignClass({2}, 72));
  ASSERT_TRUE((*doc)->undo());
  ASSERT_EQ(heard.size(), 2u);
  EXPECT_EQ(heard[0].first, path);
  EXPECT_EQ(heard[0].second, DocumentChange::Kind::kEdit);
  EXPECT_EQ(heard[1].second, DocumentChange::Kind::kUndo);
  registry.removeListener(id);
  ASSERT_TRUE((*doc)->redo());
  EXPECT_EQ(heard.size(), 2u);
}

TEST(AnnotationRegistry, ADocumentMayOutliveTheRegistry) {
  test::TempDir dir;
  std::shared_ptr<AnnotationDocument> doc;
  {
    AnnotationRegistry registry;
    registry.addListener([](const std::string&, const DocumentChange&) { FAIL(); });
    doc = *registry.adopt(sharedDocument(dir.file("000000.label")));
  }
  EXPECT_TRUE(doc->assignClass({2}, 72));  // its observer finds no registry and does nothing
}

}  // namespace
}  // namespace lps

#include <gtest/gtest.h>

#include "model/io/ResourcePaths.h"
#include "model/schema/LabelSchema.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

TEST(LabelSchema, ShippedSchemaMatchesTheOriginalYaml) {
  LPS_REQUIRE_SHARED_DATA();
  auto original = LabelSchema::load(test::sharedData("semantickitti/semantic-kitti.yaml"));
  ASSERT_TRUE(original) << original.message();
  auto shipped = LabelSchema::load(test::sourcePath("resources/schemas/semantic-kitti.yaml"));
  ASSERT_TRUE(shipped) << shipped.message();
  EXPECT_TRUE(shipped->sameAs(*original));
  EXPECT_EQ(shipped->splits(), original->splits());
  EXPECT_EQ(shipped->content(), original->content());
}

TEST(LabelSchema, LearningMapIsTheReferenceTable) {
  auto s = LabelSchema::load(defaultSchemaPath());
  ASSERT_TRUE(s) << s.message();
  // REFERENCE.md section 1, every entry.
  const std::vector<std::pair<uint32_t, int>> expected = {
      {0, 0},   {1, 0},   {52, 0},  {99, 0},  {10, 1},  {11, 2},  {13, 5},  {15, 3},  {16, 5},
      {18, 4},  {20, 5},  {30, 6},  {31, 7},  {32, 8},  {40, 9},  {44, 10}, {48, 11}, {49, 12},
      {50, 13}, {51, 14}, {60, 9},  {70, 15}, {71, 16}, {72, 17}, {80, 18}, {81, 19}, {252, 1},
      {253, 7}, {254, 6}, {255, 8}, {256, 5}, {257, 5}, {258, 4}, {259, 5}};
  for (const auto& [raw, learning] : expected) EXPECT_EQ(s->toLearning(raw), learning) << raw;
  EXPECT_EQ(s->learningMap().size(), expected.size());
  EXPECT_EQ(s->toLearning(7), -1);
  EXPECT_EQ(s->toLearning(70000), -1);
  EXPECT_EQ(s->numLearningClasses(), 20);
  EXPECT_TRUE(s->isIgnored(0));
  EXPECT_EQ(s->evaluatedClasses().size(), 19u);
  EXPECT_EQ(s->thingClasses(), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(s->stuffClasses().size(), 11u);
  EXPECT_EQ(s->toRaw(1), 10u);
  EXPECT_EQ(s->toRaw(19), 81u);
  EXPECT_EQ(s->learningName(6), "person");
}

TEST(LabelSchema, ColoursAreConvertedFromBgr) {
  auto s = LabelSchema::load(defaultSchemaPath());
  ASSERT_TRUE(s);
  // car is [245, 150, 100] in BGR order.
  EXPECT_EQ(s->rawColour(10), (Rgb{100, 150, 245}));
  EXPECT_EQ(s->rawColour(12345), (Rgb{0, 0, 0}));
}

TEST(LabelSchema, ThingsDefaultToTheSemanticKittiNamesWithoutAThingsKey) {
  LPS_REQUIRE_SHARED_DATA();
  auto s = LabelSchema::load(test::sharedData("semantickitti/semantic-kitti.yaml"));
  ASSERT_TRUE(s);
  EXPECT_EQ(s->thingClasses(), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
}

TEST(LabelSchema, ExplicitThingsKeyWins) {
  const std::string yaml =
      "labels: {0: unlabeled, 5: dog, 6: grass}\n"
      "color_map: {0: [0,0,0], 5: [1,2,3], 6: [4,5,6]}\n"
      "learning_map: {0: 0, 5: 1, 6: 2}\n"
      "learning_map_inv: {0: 0, 1: 5, 2: 6}\n"
      "learning_ignore: {0: true, 1: false, 2: false}\n"
      "things: [1]\n";
  auto s = LabelSchema::parse(yaml, "inline");
  ASSERT_TRUE(s) << s.message();
  EXPECT_TRUE(s->isThing(1));
  EXPECT_FALSE(s->isThing(2));
  EXPECT_EQ(s->rawColour(5), (Rgb{3, 2, 1}));
}

TEST(LabelSchema, BrokenFilesGiveMessages) {
  auto missing = LabelSchema::load("/nonexistent/schema.yaml");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.message().find("/nonexistent/schema.yaml"), std::string::npos);
  auto syntax = LabelSchema::parse("labels: [unclosed", "bad.yaml");
  ASSERT_FALSE(syntax);
  EXPECT_NE(syntax.message().find("bad.yaml"), std::string::npos);
  auto no_map = LabelSchema::parse("labels: {0: a}\n", "partial.yaml");
  ASSERT_FALSE(no_map);
  EXPECT_NE(no_map.message().find("color_map"), std::string::npos);
  auto hole = LabelSchema::parse(
      "labels: {0: a}\ncolor_map: {0: [0,0,0]}\nlearning_map: {0: 0, 1: 2}\n"
      "learning_map_inv: {0: 0, 2: 1}\n",
      "hole.yaml");
  ASSERT_FALSE(hole);
  EXPECT_NE(hole.message().find("learning id 1"), std::string::npos);
}

// Found by the fuzz run (tests/fuzz): each once escaped as an exception or sized a table from an
// unchecked id.
TEST(LabelSchema, DamagedFilesAreErrorsNotExceptionsOrHugeTables) {
  const std::string maps =
      "labels: {0: a, 10: b}\ncolor_map: {0: [0,0,0], 10: [1,2,3]}\n"
      "learning_map_inv: {0: 0, 1: 10}\n";
  struct Case {
    std::string yaml, expected;
  };
  const Case cases[] = {
      {"# a schema cut off after its comment\nsemantic", "not a YAML map"},  // a scalar
      {"- 1\n- 2\n", "not a YAML map"},
      {maps + "learning_map: {0: 0, 10: 2000000000}\n", "learning id 2000000000 in learning_map"},
      {"labels: {0: a}\ncolor_map: {0: [0,0,0]}\nlearning_map: {0: 0}\n"
       "learning_map_inv: {0: 0, 2147483647: 1}\n",
       "in learning_map_inv is outside"},
      {"labels: {0: a}\ncolor_map: {0: [0,0,300]}\nlearning_map: {0: 0}\n"
       "learning_map_inv: {0: 0}\n",
       "outside 0..255"},
  };
  for (const Case& c : cases) {
    Result<LabelSchema> s = badInput("not parsed");
    EXPECT_NO_THROW(s = LabelSchema::parse(c.yaml, "damaged.yaml")) << c.yaml;
    ASSERT_FALSE(s) << c.yaml;
    EXPECT_NE(s.message().find(c.expected), std::string::npos) << s.message();
    EXPECT_NE(s.message().find("damaged.yaml"), std::string::npos) << s.message();
  }
}

}  // namespace
}  // namespace lps

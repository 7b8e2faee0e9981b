// lidarseg labels of the real 40-point sample, and the shipped nuScenes schema against the
// shared nuscenes.yaml and category.json.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "model/io/PointCloudReaders.h"
#include "model/nuscenes/LidarsegFile.h"
#include "model/nuscenes/NuScenesLabels.h"
#include "model/nuscenes/NuScenesSchema.h"
#include "model/nuscenes/PanopticNpz.h"
#include "model/schema/LabelSchema.h"
#include "tests/nuscenes/NuScenesTestData.h"
#include "tests/support/ScanFiles.h"

namespace lps {
namespace {

TEST(Lidarseg, RealSampleMatchesItsBytes) {
  LPS_REQUIRE_SHARED_DATA();
  auto scan = readPointCloud(test::nuScenesLabelledSample());
  ASSERT_TRUE(scan) << scan.message();
  ASSERT_EQ(scan->size(), 40u);
  auto labels = readLidarsegFile(test::nuScenesLabelledSampleLidarseg(), scan->size());
  ASSERT_TRUE(labels) << labels.message();
  const std::string bytes = test::readWholeFileForTest(test::nuScenesLabelledSampleLidarseg());
  ASSERT_EQ(bytes.size(), 40u);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    EXPECT_EQ(labels->semantic(i), static_cast<uint8_t>(bytes[i])) << "point " << i;
    EXPECT_EQ(labels->instance(i), 0u);
  }
  // Hand-read with od: the sample opens with two driveable-surface points, then two manmade.
  EXPECT_EQ(labels->semantic(0), 24u);
  EXPECT_EQ(labels->semantic(2), 28u);
  EXPECT_EQ(labels->semantic(39), 17u);
}

TEST(Lidarseg, CountMismatchAndUnknownIndexAreReported) {
  test::TempDir dir;
  const std::string path = dir.file("x_lidarseg.bin");
  const unsigned char good[] = {0, 17, 31};
  test::writeRawFile(path, good, sizeof(good));
  auto wrong_count = readLidarsegFile(path, 4);
  ASSERT_FALSE(wrong_count);
  EXPECT_NE(wrong_count.message().find("holds 3 lidarseg labels"), std::string::npos)
      << wrong_count.message();
  EXPECT_NE(wrong_count.message().find("x_lidarseg.bin"), std::string::npos);
  EXPECT_TRUE(readLidarsegFile(path, 3));
  const unsigned char bad[] = {0, 17, 32};
  test::writeRawFile(path, bad, sizeof(bad));
  auto unknown = readLidarsegFile(path, 3);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.message().find("point 2 has class index 32"), std::string::npos)
      << unknown.message();
  EXPECT_FALSE(readLidarsegFile(dir.file("absent.bin")));
}

TEST(NuScenesLabels, PicksTheReaderByName) {
  test::TempDir dir;
  const unsigned char lidarseg[] = {24, 17};
  test::writeRawFile(dir.file("t_lidarseg.bin"), lidarseg, sizeof(lidarseg));
  PanopticLabels panoptic(2);
  panoptic.set(0, 24, 0);
  panoptic.set(1, 17, 3);
  ASSERT_TRUE(writePanopticNpz(dir.file("t_panoptic.npz"), panoptic));
  EXPECT_TRUE(isNuScenesLabelPath(dir.file("t_lidarseg.bin")));
  EXPECT_TRUE(isNuScenesLabelPath(dir.file("t_panoptic.npz")));
  EXPECT_FALSE(isNuScenesLabelPath(dir.file("000000.label")));
  auto a = readNuScenesLabels(dir.file("t_lidarseg.bin"), 2);
  ASSERT_TRUE(a) << a.message();
  EXPECT_EQ(a->raw(1), PanopticLabels::compose(17, 0));
  auto b = readNuScenesLabels(dir.file("t_panoptic.npz"), 2);
  ASSERT_TRUE(b) << b.message();
  EXPECT_EQ(*b, panoptic);
  EXPECT_FALSE(readNuScenesLabels(dir.file("t_panoptic.npz"), 3));
  auto other = readNuScenesLabels(dir.file("000000.label"));
  ASSERT_FALSE(other);
  EXPECT_NE(other.message().find("not a nuScenes label file name"), std::string::npos);
}

TEST(NuScenesSchema, LearningMapEqualsTheSharedNuScenesYaml) {
  LPS_REQUIRE_SHARED_DATA();
  auto schema = LabelSchema::load(nuScenesSchemaPath());
  ASSERT_TRUE(schema) << schema.message();
  const YAML::Node shared = YAML::LoadFile(test::sharedData("nuscenes/nuscenes.yaml"));
  std::map<uint32_t, int> expected;
  for (const auto& kv : shared["learning_map"]) {
    expected[kv.first.as<uint32_t>()] = kv.second.as<int>();
  }
  ASSERT_EQ(expected.size(), 32u);
  EXPECT_EQ(schema->learningMap(), expected);
  for (const auto& kv : shared["labels"]) {
    EXPECT_EQ(schema->rawName(kv.first.as<uint32_t>()), kv.second.as<std::string>());
  }
  // Each learning class shows a raw class that maps back to it, named as in labels_16.
  for (const auto& kv : shared["labels_16"]) {
    const int l = kv.first.as<int>();
    EXPECT_EQ(schema->toLearning(schema->toRaw(l)), l) << kv.second.as<std::string>();
  }
}

TEST(NuScenesSchema, NamesAreTheLidarsegIndicesOfCategoryJson) {
  LPS_REQUIRE_SHARED_DATA();
  auto schema = LabelSchema::load(nuScenesSchemaPath());
  ASSERT_TRUE(schema) << schema.message();
  std::ifstream in(test::sharedData("nuscenes/v1.0-mini/category.json"));
  const auto categories = nlohmann::json::parse(in);
  ASSERT_GE(categories.size(), 10u);  // the mini split's file lists 14
  for (const auto& c : categories) {
    EXPECT_EQ(schema->rawName(c["index"].get<uint32_t>()), c["name"].get<std::string>());
  }
}

TEST(NuScenesSchema, ThingsStuffIgnoreAndColours) {
  auto schema = LabelSchema::load(nuScenesSchemaPath());
  ASSERT_TRUE(schema) << schema.message();
  EXPECT_EQ(schema->name(), "nuscenes");
  EXPECT_EQ(schema->rawNames().size(), 32u);
  EXPECT_EQ(schema->numLearningClasses(), 17);
  EXPECT_EQ(schema->thingClasses(), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(schema->stuffClasses(), (std::vector<int>{11, 12, 13, 14, 15, 16}));
  EXPECT_TRUE(schema->isIgnored(0));
  EXPECT_EQ(schema->toLearning(17), 4);  // vehicle.car -> car
  EXPECT_EQ(schema->toLearning(31), 0);  // vehicle.ego ignored
  EXPECT_EQ(schema->toLearning(32), -1);
  // color_map is BGR on disk: the devkit's car orange is RGB (255, 158, 0).
  EXPECT_EQ(schema->rawColour(17), (Rgb{255, 158, 0}));
  EXPECT_EQ(schema->rawColour(24), (Rgb{0, 207, 191}));
  for (uint32_t raw = 0; raw < 32; ++raw) EXPECT_TRUE(schema->knowsRaw(raw)) << raw;
}

}  // namespace
}  // namespace lps

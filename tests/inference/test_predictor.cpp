// The facade end to end on a real SemanticKITTI scan with a randomly initialised lite model.

#include <gtest/gtest.h>

#include "inference/Predictor.h"
#include "inference/WeightsFile.h"
#include "model/io/AtomicFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "tests/support/TestData.h"

namespace lps::inference {
namespace {

TEST(Predictor, RealScanGetsOneLabelPerPoint) {
  LPS_REQUIRE_SHARED_DATA();
  auto schema = LabelSchema::load(defaultSchemaPath());
  ASSERT_TRUE(schema) << schema.message();
  test::TempDir dir;
  const std::string model = dir.file("lite.h5");
  ASSERT_TRUE(createRandomWeightsFile(EfficientLpsConfig::lite(), *schema, 4, model));
  auto predictor =
      Predictor::load(model, *schema, PredictorOptions().setThreads(2).keepImageOutputs(true));
  ASSERT_TRUE(predictor) << predictor.message();
  auto scan = readKittiBin(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan) << scan.message();

  auto prediction = predictor->predict(*scan);
  ASSERT_TRUE(prediction) << prediction.message();
  EXPECT_EQ(prediction->labels.size(), scan->size());
  EXPECT_EQ(prediction->confidence.size(), scan->size());
  EXPECT_EQ(prediction->vote_share.size(), scan->size());
  for (std::size_t i = 0; i < scan->size(); ++i) {
    const uint32_t sem = prediction->labels.semantic(i);
    ASSERT_TRUE(sem == 0 || schema->toLearning(sem) > 0) << "point " << i << " raw " << sem;
    ASSERT_GE(prediction->confidence[i], 0.f);
    ASSERT_LE(prediction->confidence[i], 1.f);
  }
  for (const PredictedInstance& inst : prediction->instances) {
    EXPECT_TRUE(schema->isThing(inst.learning_class));
    EXPECT_GT(inst.point_count, 0u);
    for (int a = 0; a < 3; ++a) EXPECT_LE(inst.box_min[a], inst.box_max[a]);
  }
  EXPECT_GT(prediction->timings.network_ms, 0);
  ASSERT_TRUE(prediction->image.has_value());
  EXPECT_EQ(prediction->image->height, 64);
  EXPECT_EQ(prediction->image->width, 1024);
  EXPECT_EQ(prediction->image->semantic_logits.size(), 20u * 64u * 1024u);

  // Deterministic: the same scan gives the same labels.
  auto again = predictor->predict(*scan);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->labels, prediction->labels);
}

TEST(Predictor, RejectsMissingModelAndEmptyScan) {
  auto schema = LabelSchema::load(defaultSchemaPath());
  ASSERT_TRUE(schema);
  test::TempDir dir;
  EXPECT_FALSE(Predictor::load(dir.file("missing.h5"), *schema));
  const std::string model = dir.file("lite.h5");
  auto config = EfficientLpsConfig::lite();
  config.setInputSize(64, 128).setProjection(64, 128);
  ASSERT_TRUE(createRandomWeightsFile(config, *schema, 4, model));
  auto predictor = Predictor::load(model, *schema);
  ASSERT_TRUE(predictor);
  EXPECT_FALSE(predictor->predict(Scan{}));
}

// `text` with its first `from` replaced by `to` (which must occur).
std::string replacedOnce(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(Predictor, RefusesAModelMadeForAnotherSchema) {
  auto schema = LabelSchema::load(defaultSchemaPath());
  ASSERT_TRUE(schema);
  auto yaml = readWholeFile(defaultSchemaPath());
  ASSERT_TRUE(yaml);
  // Same class count and thing classes, so only the names tell the schemas apart.
  auto renamed = LabelSchema::parse(
      replacedOnce(*yaml, "name: semantic-kitti", "name: my-kitti"), "renamed.yaml");
  auto relabelled =
      LabelSchema::parse(replacedOnce(*yaml, "40: \"road\"", "40: \"street\""), "relabelled.yaml");
  ASSERT_TRUE(renamed) << renamed.message();
  ASSERT_TRUE(relabelled) << relabelled.message();
  ASSERT_EQ(relabelled->name(), schema->name());
  test::TempDir dir;
  const std::string model = dir.file("lite.h5");
  auto config = EfficientLpsConfig::lite();
  config.setInputSize(64, 128).setProjection(64, 128);
  ASSERT_TRUE(createRandomWeightsFile(config, *schema, 4, model));
  ASSERT_TRUE(Predictor::load(model, *schema));

  auto other_name = Predictor::load(model, *renamed);
  ASSERT_FALSE(other_name);
  EXPECT_NE(other_name.message().find("made for schema 'semantic-kitti', the schema in use is "
                                      "'my-kitti'"),
            std::string::npos)
      << other_name.message();
  auto other_class = Predictor::load(model, *relabelled);
  ASSERT_FALSE(other_class);
  EXPECT_NE(other_class.message().find("class 9 is 'road', schema semantic-kitti has 'street'"),
            std::string::npos)
      << other_class.message();
}

}  // namespace
}  // namespace lps::inference

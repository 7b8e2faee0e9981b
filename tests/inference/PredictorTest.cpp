// The facade end to end on a real SemanticKITTI scan with a randomly initialised lite model.

#include <gtest/gtest.h>

#include "inference/ModelFile.h"
#include "inference/Predictor.h"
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
  ASSERT_TRUE(createRandomModel(EfficientLpsConfig::lite(), *schema, 4, model));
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
  ASSERT_TRUE(createRandomModel(config, *schema, 4, model));
  auto predictor = Predictor::load(model, *schema);
  ASSERT_TRUE(predictor);
  EXPECT_FALSE(predictor->predict(Scan{}));
}

}  // namespace
}  // namespace lps::inference

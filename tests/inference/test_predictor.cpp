// The facade end to end on a real SemanticKITTI scan with a randomly initialised lite model.

#include <gtest/gtest.h>

#include <cstring>
#include <optional>
#include <thread>
#include <utility>

#include "inference/Predictor.h"
#include "inference/TorchThreads.h"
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
  auto renamed = LabelSchema::parse(replacedOnce(*yaml, "name: semantic-kitti", "name: my-kitti"),
                                    "renamed.yaml");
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

// Same bits, not just the same values within a tolerance.
template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(Predictor, ConcurrentCallsGiveTheBitsOfOneAtATime) {
  // Batch prediction keeps two scans in flight on one Predictor: the bundled model on the three
  // real scans, predicted one after the other and then from two threads at once (each thread
  // its own scans, several rounds), must give identical labels, confidences and vote shares.
  LPS_REQUIRE_SHARED_DATA();
  auto schema = LabelSchema::load(defaultSchemaPath());
  ASSERT_TRUE(schema);
  auto predictor = Predictor::load(resourcePath("models/efficientlps-lite.h5"), *schema,
                                   PredictorOptions().setThreads(1));
  ASSERT_TRUE(predictor) << predictor.message();
  EXPECT_EQ(intraOpThreads(), 1);
  std::vector<Scan> scans;
  for (const char* frame : {"000000", "000001", "000002"}) {
    auto scan = readKittiBin(
        test::sharedData(std::string("semantickitti/sequences/00/velodyne/") + frame + ".bin"));
    ASSERT_TRUE(scan) << scan.message();
    scans.push_back(std::move(*scan));
  }
  std::vector<Prediction> sequential;
  for (const Scan& scan : scans) {
    auto p = predictor->predict(scan);
    ASSERT_TRUE(p) << p.message();
    sequential.push_back(std::move(*p));
  }
  // Thread t predicts scans t, t+2, ... of a list that runs over the scans twice.
  const std::size_t jobs = 2 * scans.size();
  std::vector<std::optional<Prediction>> concurrent(jobs);
  auto worker = [&](std::size_t first) {
    for (std::size_t j = first; j < jobs; j += 2) {
      auto p = predictor->predict(scans[j % scans.size()]);
      if (p) concurrent[j] = std::move(*p);
    }
  };
  std::thread other(worker, 1);
  worker(0);
  other.join();
  for (std::size_t j = 0; j < jobs; ++j) {
    ASSERT_TRUE(concurrent[j].has_value()) << "job " << j;
    const Prediction& want = sequential[j % scans.size()];
    EXPECT_EQ(concurrent[j]->labels, want.labels) << "job " << j;
    EXPECT_TRUE(sameBytes(concurrent[j]->confidence, want.confidence)) << "job " << j;
    EXPECT_TRUE(sameBytes(concurrent[j]->vote_share, want.vote_share)) << "job " << j;
    EXPECT_EQ(concurrent[j]->instances.size(), want.instances.size()) << "job " << j;
  }
}

TEST(Predictor, ThreadsAreAProcessSettingAppliedByLoadAndSetOptions) {
  auto schema = LabelSchema::load(defaultSchemaPath());
  ASSERT_TRUE(schema);
  test::TempDir dir;
  const std::string model = dir.file("lite.h5");
  auto config = EfficientLpsConfig::lite();
  config.setInputSize(64, 128).setProjection(64, 128);
  ASSERT_TRUE(createRandomWeightsFile(config, *schema, 4, model));
  auto predictor = Predictor::load(model, *schema, PredictorOptions().setThreads(2));
  ASSERT_TRUE(predictor);
  EXPECT_EQ(intraOpThreads(), 2);
  predictor->setOptions(PredictorOptions().setThreads(1));
  EXPECT_EQ(intraOpThreads(), 1);
  EXPECT_EQ(predictor->options().threads, 1);
  useIntraOpThreads(0);  // at least one
  EXPECT_EQ(intraOpThreads(), 1);
}

TEST(PredictionThreads, OneScanInFlightPerThreadUnlessFewerScansOrFixed) {
  auto split = [](int threads, std::size_t scans, int in_flight) {
    const PredictionThreads t = splitPredictionThreads(threads, scans, in_flight);
    return std::make_pair(t.scans_in_flight, t.intra_op);
  };
  using P = std::pair<int, int>;
  EXPECT_EQ(split(1, 10, 0), P(1, 1));
  EXPECT_EQ(split(2, 10, 0), P(2, 1));
  EXPECT_EQ(split(4, 10, 0), P(4, 1));
  EXPECT_EQ(split(2, 1, 0), P(1, 2));  // one scan: both threads on its operators
  EXPECT_EQ(split(4, 2, 0), P(2, 2));
  EXPECT_EQ(split(2, 10, 1), P(1, 2));  // fixed: one in flight, two intra-op threads
  EXPECT_EQ(split(4, 10, 3), P(3, 1));
  EXPECT_EQ(split(2, 10, 5), P(2, 1));  // never more in flight than threads
  EXPECT_EQ(split(0, 10, 0), P(1, 1));
  EXPECT_EQ(split(2, 0, 0), P(2, 1));  // unknown count: as for many
}

}  // namespace
}  // namespace lps::inference

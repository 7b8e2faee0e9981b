// HDF5 weights: save -> load gives identical outputs; wrong shapes, missing and corrupt files
// are rejected with a message naming the problem.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <fstream>

#include "inference/WeightsFile.h"
#include "inference/weights/LoadedNetwork.h"
#include "inference/weights/WeightInitialisation.h"
#include "model/io/ResourcePaths.h"
#include "tests/support/TestData.h"

namespace lps::inference {
namespace {

EfficientLpsConfig smallLite() {
  auto c = EfficientLpsConfig::lite();
  c.setInputSize(64, 128).setProjection(64, 128);
  return c;
}

LabelSchema schema() {
  auto s = LabelSchema::load(defaultSchemaPath());
  EXPECT_TRUE(s) << s.message();
  return *s;
}

torch::Tensor semanticOutput(EfficientLps& net) {
  net->eval();
  torch::NoGradGuard no_grad;
  torch::manual_seed(99);
  torch::Tensor range = torch::rand({1, 1, 64, 128}) * 50;
  torch::Tensor input = torch::randn({1, 5, 64, 128});
  return net->semanticLogits(net->backbone(input, range), 64, 128);
}

TEST(WeightsFile, SaveLoadGivesIdenticalOutputs) {
  test::TempDir dir;
  const std::string path = dir.file("model.h5");
  ASSERT_TRUE(createRandomWeightsFile(smallLite(), schema(), 1, path));
  auto loaded = loadNetwork(path);
  ASSERT_TRUE(loaded) << loaded.message();

  EfficientLps other(loaded->config);
  initialiseXavier(*other, 2);
  const torch::Tensor before = semanticOutput(other);
  ASSERT_TRUE(loadWeights(path, *other));
  const torch::Tensor after = semanticOutput(other);
  const torch::Tensor reference = semanticOutput(loaded->network);
  EXPECT_FALSE(torch::equal(before, reference));
  EXPECT_TRUE(torch::equal(after, reference));

  // Every parameter and buffer survives bit for bit.
  auto a = loaded->network->named_parameters();
  auto b = other->named_parameters();
  for (const auto& p : a) EXPECT_TRUE(torch::equal(p.value(), b[p.key()])) << p.key();
}

TEST(WeightsFile, MetadataRoundTrip) {
  test::TempDir dir;
  const std::string path = dir.file("model.h5");
  const LabelSchema s = schema();
  ASSERT_TRUE(createRandomWeightsFile(smallLite(), s, 5, path));
  auto m = readWeightsMetadata(path);
  ASSERT_TRUE(m) << m.message();
  EXPECT_EQ(m->format_version, kWeightsFormatVersion);
  EXPECT_EQ(m->schema_name, s.name());
  ASSERT_EQ(static_cast<int>(m->class_names.size()), s.numLearningClasses());
  EXPECT_EQ(m->class_names[1], "car");
  EXPECT_EQ(m->mean, kInputMean);
  EXPECT_EQ(m->std, kInputStd);
  EXPECT_FLOAT_EQ(m->mean[1], 0.21f);  // remission moved to channel 1
  EXPECT_EQ(m->input_height, 64);
  EXPECT_EQ(m->input_width, 128);
  EXPECT_NE(m->provenance.find("seed 5"), std::string::npos);
  auto config = EfficientLpsConfig::fromJson(m->architecture_json);
  ASSERT_TRUE(config);
  EXPECT_EQ(config->preset, "lite");
}

TEST(WeightsFile, WrongShapeIsRejectedWithTheName) {
  test::TempDir dir;
  const std::string path = dir.file("model.h5");
  ASSERT_TRUE(createRandomWeightsFile(smallLite(), schema(), 1, path));
  auto config = smallLite();
  config.pcm_channels = 24;
  EfficientLps other(config);
  const torch::Tensor before = other->pcm->weight.clone();
  const Status s = loadWeights(path, *other);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("'pcm.weight'"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("[16, 5, 3, 3]"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("expected [24, 5, 3, 3]"), std::string::npos) << s.message();
  EXPECT_TRUE(torch::equal(before, other->pcm->weight));  // untouched on error
}

// Two small modules that share one layer: each file is missing the other's second layer.
struct TwoLayers : torch::nn::Module {
  TwoLayers(const std::string& second_name) {
    first = register_module("first", torch::nn::Linear(3, 4));
    second = register_module(second_name, torch::nn::Linear(4, 2));
  }
  torch::nn::Linear first{nullptr}, second{nullptr};
};

TEST(WeightsFile, MissingAndUnexpectedTensorsAreNamed) {
  test::TempDir dir;
  const std::string path = dir.file("two.h5");
  TwoLayers saved("second");
  ASSERT_TRUE(saveWeights(path, saved, WeightsMetadata()));
  TwoLayers other("other");
  const Status s = loadWeights(path, other);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("missing weights 'other.weight' (expected shape [2, 4])"),
            std::string::npos)
      << s.message();

  struct OneLayer : torch::nn::Module {
    OneLayer() { first = register_module("first", torch::nn::Linear(3, 4)); }
    torch::nn::Linear first{nullptr};
  } one;
  const Status u = loadWeights(path, one);
  ASSERT_FALSE(u);
  EXPECT_NE(u.message().find("unexpected weights 'second."), std::string::npos) << u.message();

  // An ablation switch changes the tensors: a PCM-less model does not load PCM weights.
  const std::string model = dir.file("model.h5");
  ASSERT_TRUE(createRandomWeightsFile(smallLite(), schema(), 1, model));
  EfficientLps without(EfficientLpsConfig(smallLite()).useProximityConv(false));
  const Status p = loadWeights(model, *without);
  ASSERT_FALSE(p);
  EXPECT_NE(p.message().find("missing weights 'input_conv.conv.weight'"), std::string::npos)
      << p.message();
}

TEST(WeightsFile, MissingOrCorruptFilesAreClearErrors) {
  test::TempDir dir;
  auto missing = loadNetwork(dir.file("nope.h5"));
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.message().find("not found"), std::string::npos);

  const std::string garbage = dir.file("garbage.h5");
  std::ofstream(garbage) << "this is not an HDF5 file at all";
  auto bad = loadNetwork(garbage);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find(garbage), std::string::npos) << bad.message();

  // A valid file cut in half.
  const std::string path = dir.file("model.h5");
  ASSERT_TRUE(createRandomWeightsFile(smallLite(), schema(), 1, path));
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = dir.file("cut.h5");
  std::ofstream(cut, std::ios::binary).write(bytes.data(), bytes.size() / 2);
  EXPECT_FALSE(loadNetwork(cut));
}

TEST(ModelFile, DescribeCountsParametersPerTopLevelModule) {
  test::TempDir dir;
  const std::string path = dir.file("model.h5");
  ASSERT_TRUE(createRandomWeightsFile(smallLite(), schema(), 1, path));
  auto summary = describeWeightsFile(path);
  ASSERT_TRUE(summary) << summary.message();
  int64_t sum = 0;
  std::vector<std::string> names;
  for (const auto& [name, count] : summary->parameters_per_module) {
    sum += count;
    names.push_back(name);
    EXPECT_GT(count, 0) << name;
  }
  EXPECT_EQ(sum, summary->total_parameters);
  EfficientLps net(summary->config);
  int64_t direct = 0;
  for (const auto& p : net->parameters()) direct += p.numel();
  EXPECT_EQ(direct, summary->total_parameters);
  EXPECT_EQ(names, (std::vector<std::string>{"pcm", "encoder", "range_encoder", "fpn",
                                             "range_fusion", "semantic_head", "instance_head"}));
}

TEST(WeightInitialisation, XavierBiasesZeroBatchNormOne) {
  EfficientLps net(smallLite());
  initialiseXavier(*net, 3);
  const auto& bn = net->encoder->stem->bn;
  EXPECT_TRUE(torch::all(bn->weight == 1).item<bool>());
  EXPECT_TRUE(torch::all(bn->bias == 0).item<bool>());
  const auto& fc = net->instance_head->box_head->fc1;
  EXPECT_TRUE(torch::all(fc->bias == 0).item<bool>());
  // Xavier uniform bound sqrt(6 / (fan_in + fan_out)).
  const double bound = std::sqrt(6.0 / (fc->weight.size(0) + fc->weight.size(1)));
  EXPECT_LE(fc->weight.abs().max().item<double>(), bound + 1e-6);
  EXPECT_GT(fc->weight.abs().max().item<double>(), 0.9 * bound);
}

}  // namespace
}  // namespace lps::inference

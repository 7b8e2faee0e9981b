// Output shapes of every stage for both presets (b5 at a reduced input size: the full
// 256 x 4096 forward needs several GB and minutes on a CPU), and every ablation switch.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "inference/EfficientLps.h"

namespace lps::inference {
namespace {

using Shape = std::vector<int64_t>;

TEST(EfficientNetScaling, RoundsChannelsAndRepeatsLikeTheReference) {
  EXPECT_EQ(roundFilters(32, 1.6), 48);
  EXPECT_EQ(roundFilters(24, 1.6), 40);
  EXPECT_EQ(roundFilters(112, 1.6), 176);
  EXPECT_EQ(roundFilters(1280, 1.6), 2048);
  EXPECT_EQ(roundFilters(32, 0.1), 8);
  EXPECT_EQ(roundFilters(112, 0.1), 16);  // 8 would be more than 10% below 11.2
  EXPECT_EQ(roundRepeats(4, 2.2), 9);
  EXPECT_EQ(roundRepeats(1, 0.1), 1);
}

TEST(EfficientNetScaling, B5EncoderHasTheOfficialFeatureChannels) {
  EfficientNetEncoder encoder(EfficientNetOptions(32, 1.6, 2.2));
  EXPECT_EQ(encoder->outputChannels(), (std::array<int64_t, 4>{40, 64, 176, 2048}));
  // B0 repeats 1,2,2,3,3,4,1 scaled by 2.2 and ceiled.
  EXPECT_EQ(encoder->blockCount(), 3 + 5 + 5 + 7 + 7 + 9 + 3);
  EfficientNetEncoder ren(EfficientNetOptions(1, 0.1, 0.1));
  EXPECT_EQ(ren->outputChannels(), (std::array<int64_t, 4>{8, 8, 16, 128}));
  EXPECT_EQ(ren->blockCount(), 7);
}

void expectStageShapes(const EfficientLpsConfig& config, int64_t h, int64_t w) {
  EfficientLps net(config);
  net->eval();
  torch::NoGradGuard no_grad;
  torch::manual_seed(1);
  torch::Tensor range = torch::rand({1, 1, h, w}) * 60;
  torch::Tensor input = torch::randn({1, 5, h, w});
  ControlParameters controls;
  controls.setConfidenceThreshold(0.0).setRcnnScoreThreshold(0.0).setMaxDetections(20);
  const NetworkOutput out = net->forward(input, range, controls);
  const auto enc = net->encoder->outputChannels();
  const int64_t f = config.fpn_channels;
  const int64_t scales[4] = {4, 8, 16, 32};
  for (int s = 0; s < 4; ++s) {
    const Shape spatial{h / scales[s], w / scales[s]};
    EXPECT_EQ(out.backbone.encoder[s].sizes(), (Shape{1, enc[s], spatial[0], spatial[1]}));
    EXPECT_EQ(out.backbone.fpn[s].sizes(), (Shape{1, f, spatial[0], spatial[1]}));
    EXPECT_EQ(out.backbone.pyramid[s].sizes(), (Shape{1, f, spatial[0], spatial[1]}));
    EXPECT_EQ(out.backbone.range[s].size(2), spatial[0]);
    EXPECT_EQ(out.backbone.range[s].size(3), spatial[1]);
  }
  EXPECT_EQ(out.semantic_logits.sizes(), (Shape{1, config.num_classes, h, w}));
  ASSERT_EQ(out.detections.size(), 1u);
  const Detections& d = out.detections[0];
  const int64_t n = d.boxes.size(0);
  EXPECT_GT(n, 0);  // with all thresholds at 0 a random network still detects
  EXPECT_LE(n, 20);
  EXPECT_EQ(d.scores.sizes(), (Shape{n}));
  EXPECT_EQ(d.masks.sizes(), (Shape{n, 28, 28}));
  if (n > 0) {
    EXPECT_GE(d.boxes.min().item<float>(), 0.f);
    EXPECT_LE(d.boxes.select(1, 2).max().item<float>(), static_cast<float>(w));
    EXPECT_LE(d.boxes.select(1, 3).max().item<float>(), static_cast<float>(h));
    EXPECT_LT(d.things.max().item<int64_t>(), config.numThingClasses());
  }
}

TEST(NetworkShapes, LiteAtItsInputSize) {
  const auto c = EfficientLpsConfig::lite();
  expectStageShapes(c, c.input_height, c.input_width);
}

TEST(NetworkShapes, B5AtReducedInputSize) {
  auto c = EfficientLpsConfig::b5();
  c.setInputSize(64, 256);
  expectStageShapes(c, 64, 256);
}

TEST(NetworkShapes, EveryAblationSwitchBuildsAndRuns) {
  auto base = EfficientLpsConfig::lite();
  base.setInputSize(64, 128);
  std::vector<EfficientLpsConfig> variants;
  variants.push_back(EfficientLpsConfig(base).useProximityConv(false));
  variants.push_back(EfficientLpsConfig(base).setPcmGrid(7, 3));
  variants.push_back(EfficientLpsConfig(base).setPcmGrid(7, 5));
  variants.push_back(EfficientLpsConfig(base).useRangeEncoder(false));
  variants.push_back(EfficientLpsConfig(base).useRangeGuidedHeads(false));
  for (RangeFusionMode m :
       {RangeFusionMode::kNone, RangeFusionMode::kAdditive, RangeFusionMode::kConcatenative}) {
    variants.push_back(EfficientLpsConfig(base).setRangeFusion(m));
  }
  for (const auto& v : variants) {
    SCOPED_TRACE(v.toJson());
    expectStageShapes(v, 64, 128);
  }
}

TEST(NetworkShapes, SwitchesChangeTheModules) {
  auto c = EfficientLpsConfig::lite();
  EXPECT_TRUE(EfficientLps(c)->pcm);
  EXPECT_FALSE(EfficientLps(EfficientLpsConfig(c).useProximityConv(false))->pcm);
  EXPECT_FALSE(EfficientLps(EfficientLpsConfig(c).useRangeEncoder(false))->range_encoder);
  EXPECT_FALSE(EfficientLps(EfficientLpsConfig(c).useRangeGuidedHeads(false))
                   ->semantic_head->dpc_32->branch_b);
  // RDPC at paper widths concatenates 6 x 256 channels.
  RangeGuidedDpc dpc(DpcOptions(256, 8));
  EXPECT_EQ(dpc->concatChannels(), 1536);
}

TEST(ArchitectureConfig, JsonRoundTripAndValidation) {
  auto c = EfficientLpsConfig::lite();
  c.setRangeFusion(RangeFusionMode::kAdditive).useRangeEncoder(false);
  auto back = EfficientLpsConfig::fromJson(c.toJson());
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(back->toJson(), c.toJson());
  EXPECT_FALSE(EfficientLpsConfig::fromJson("{not json"));
  EXPECT_FALSE(EfficientLpsConfig::fromJson(R"({"pcm_kernel": 4})"));
  EXPECT_FALSE(EfficientLpsConfig::fromJson(R"({"range_fusion": "multiply"})"));
  // An unknown key (here a misspelt encoder_depth) is refused and named, not ignored.
  auto misspelt = EfficientLpsConfig::fromJson(R"({"encoder_dept": 1.4})");
  ASSERT_FALSE(misspelt);
  EXPECT_NE(misspelt.message().find("'encoder_dept' is unknown"), std::string::npos)
      << misspelt.message();
  EXPECT_NE(misspelt.message().find("encoder_depth"), std::string::npos) << misspelt.message();
  EXPECT_FALSE(EfficientLpsConfig::fromPreset("b7"));
}

}  // namespace
}  // namespace lps::inference

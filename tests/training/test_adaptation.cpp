// Sim-to-real adaptation pieces: LaserMix on hand-made range images, the batch composition of
// simulated and pseudo-labelled scans, remission dropout, and the losses ignoring what the
// pseudo-label generator left unlabelled.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "inference/Trainer.h"
#include "inference/losses/InstanceTargets.h"
#include "inference/losses/SemanticLosses.h"
#include "inference/training/BatchComposition.h"
#include "inference/training/HeldOutScans.h"
#include "inference/training/LaserMix.h"
#include "inference/training/SampleLoader.h"
#include "inference/training/ThingPasting.h"
#include "model/io/ResourcePaths.h"
#include "tests/support/TestData.h"
#include "tests/support/TinyArchitecture.h"

namespace lps::inference {
namespace {
namespace fs = std::filesystem;

// A 5-channel H x W sample whose every value names its source: input = tag * 1000 + channel *
// 100 + row * 10 + col, range = tag + row, labels = tag * 10 + row; occupancy alternates.
TrainingSample taggedSample(int tag, int64_t h, int64_t w) {
  TrainingSample s;
  s.input = torch::zeros({5, h, w});
  s.range = torch::zeros({1, h, w});
  s.semantic = torch::zeros({h, w}, torch::kLong);
  s.instance = torch::zeros({h, w}, torch::kLong);
  s.occupied = torch::zeros({h, w}, torch::kBool);
  for (int64_t r = 0; r < h; ++r) {
    for (int64_t c = 0; c < w; ++c) {
      for (int64_t ch = 0; ch < 5; ++ch) s.input[ch][r][c] = tag * 1000 + ch * 100 + r * 10 + c;
      s.range[0][r][c] = tag + r;
      s.semantic[r][c] = tag * 10 + r;
      s.instance[r][c] = c == 0 ? 0 : tag + r;  // column 0: stuff
      s.occupied[r][c] = (r + c + tag) % 2 == 0;
    }
  }
  return s;
}

void expectRowsFrom(const TrainingSample& mixed, const TrainingSample& base,
                    const TrainingSample& partner, const std::vector<int>& partner_rows) {
  const int64_t h = base.semantic.size(0);
  for (int64_t r = 0; r < h; ++r) {
    const bool p = std::count(partner_rows.begin(), partner_rows.end(), r) > 0;
    const TrainingSample& src = p ? partner : base;
    EXPECT_TRUE(mixed.input.select(1, r).equal(src.input.select(1, r))) << "row " << r;
    EXPECT_TRUE(mixed.range.select(1, r).equal(src.range.select(1, r))) << "row " << r;
    EXPECT_TRUE(mixed.occupied[r].equal(src.occupied[r])) << "row " << r;
    EXPECT_TRUE(mixed.semantic[r].equal(src.semantic[r])) << "row " << r;
    for (int64_t c = 0; c < base.semantic.size(1); ++c) {
      const int64_t id = src.instance[r][c].item<int64_t>();
      const int64_t want = p && id > 0 ? id + kPartnerInstanceOffset : id;
      EXPECT_EQ(mixed.instance[r][c].item<int64_t>(), want) << "row " << r << " col " << c;
    }
  }
}

TEST(LaserMix, BandsCoverEveryRowOnceInEqualGroups) {
  EXPECT_EQ(rowBands(6, 3), (std::vector<int>{0, 0, 1, 1, 2, 2}));
  EXPECT_EQ(rowBands(6, 4), (std::vector<int>{0, 1, 1, 2, 3, 3}));  // k * 6 / 4: 0, 1, 3, 4, 6
  EXPECT_EQ(rowBands(5, 1), (std::vector<int>{0, 0, 0, 0, 0}));
  EXPECT_EQ(rowBands(4, 4), (std::vector<int>{0, 1, 2, 3}));
}

TEST(LaserMix, OddBandsComeFromThePartnerWithEveryChannelAndLabel) {
  const auto a = taggedSample(1, 6, 3), b = taggedSample(2, 6, 3);
  expectRowsFrom(laserMix(a, b, 3, 1), a, b, {2, 3});
  expectRowsFrom(laserMix(a, b, 3, 0), a, b, {0, 1, 4, 5});
  expectRowsFrom(laserMix(a, b, 4, 1), a, b, {1, 2, 4, 5});
  expectRowsFrom(laserMix(b, a, 6, 0), b, a, {0, 2, 4});
}

TEST(LaserMix, APartnerInstanceNeverMergesWithABaseInstanceOfTheSameId) {
  auto a = taggedSample(1, 4, 2), b = taggedSample(1, 4, 2);  // identical ids in both
  const auto mixed = laserMix(a, b, 2, 1);
  EXPECT_EQ(mixed.instance[0][1].item<int64_t>(), 1);                           // base row 0
  EXPECT_EQ(mixed.instance[2][1].item<int64_t>(), 3 + kPartnerInstanceOffset);  // partner row 2
  EXPECT_EQ(mixed.instance[2][0].item<int64_t>(), 0);                           // stuff stays 0
}

TEST(LaserMix, RefusesSamplesOfDifferentSizesAndImpossibleBandCounts) {
  EXPECT_THROW(laserMix(taggedSample(1, 6, 3), taggedSample(2, 4, 3), 2, 0), std::invalid_argument);
  EXPECT_THROW(laserMix(taggedSample(1, 6, 3), taggedSample(2, 6, 3), 7, 0), std::invalid_argument);
  EXPECT_THROW(laserMix(taggedSample(1, 6, 3), taggedSample(2, 6, 3), 0, 0), std::invalid_argument);
}

// Source pixels (row, col): (0,0) car in front of the target -> pasted; (0,1) car behind the
// target's point -> not; (1,1) car where the target is empty -> pasted; (2,0) road -> not (stuff);
// (2,2) car without an instance id -> not; (3,1) person where the target is empty -> pasted.
TEST(ThingPasting, SimulatedThingsReplaceOnlyFartherOrEmptyRealPixels) {
  auto target = taggedSample(1, 4, 3), source = taggedSample(2, 4, 3);
  source.semantic.fill_(9);  // road: stuff
  source.instance.fill_(0);
  source.occupied.fill_(true);
  source.range.fill_(5.f);
  target.occupied.fill_(true);
  target.range.fill_(10.f);
  auto put = [&](int r, int c, int64_t cls, int64_t id, float source_range, bool target_empty) {
    source.semantic[r][c] = cls;
    source.instance[r][c] = id;
    source.range[0][r][c] = source_range;
    if (target_empty) {
      target.occupied[r][c] = false;
      target.range[0][r][c] = 0.f;
    }
  };
  put(0, 0, 1, 7, 4.f, false);
  put(0, 1, 1, 7, 12.f, false);
  put(1, 1, 1, 8, 30.f, true);
  put(2, 2, 1, 0, 4.f, false);
  put(3, 1, 6, 3, 4.f, true);
  const std::vector<std::pair<int, int>> pasted = {{0, 0}, {1, 1}, {3, 1}};
  const auto mixed = pasteThings(target, source, {1, 2, 3, 4, 5, 6, 7, 8});
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 3; ++c) {
      const bool p = std::count(pasted.begin(), pasted.end(), std::make_pair(r, c)) > 0;
      const auto& src = p ? source : target;
      for (int ch = 0; ch < 5; ++ch) {
        EXPECT_EQ(mixed.input[ch][r][c].item<float>(), src.input[ch][r][c].item<float>());
      }
      EXPECT_EQ(mixed.range[0][r][c].item<float>(), src.range[0][r][c].item<float>());
      EXPECT_EQ(mixed.occupied[r][c].item<bool>(), src.occupied[r][c].item<bool>());
      EXPECT_EQ(mixed.semantic[r][c].item<int64_t>(), src.semantic[r][c].item<int64_t>());
      const int64_t id = src.instance[r][c].item<int64_t>();
      EXPECT_EQ(mixed.instance[r][c].item<int64_t>(), p ? id + kPartnerInstanceOffset : id)
          << r << "," << c;
    }
  }
}

TEST(BatchComposition, PseudoSlotsAreExactlyTheRatioSpreadEvenly) {
  // r = 1/2: every other slot, starting with the second.
  for (int k = 0; k < 8; ++k) EXPECT_EQ(slotIsPseudo(k, 0.5), k % 2 == 1) << k;
  int total = 0;
  for (int k = 0; k < 400; ++k) {
    total += slotIsPseudo(k, 0.25);
    if (k % 4 == 3) {
      EXPECT_EQ(total, (k + 1) / 4) << "after slot " << k;  // one in every four
    }
  }
  for (int k = 0; k < 50; ++k) {
    EXPECT_FALSE(slotIsPseudo(k, 0.0));
    EXPECT_TRUE(slotIsPseudo(k, 1.0));
  }
}

TEST(BatchComposition, WithoutPseudoMixOrDropoutTheBatchesArePlainTrainings) {
  BatchCompositionOptions o;
  o.seed = 7;
  o.batch_size = 3;
  o.labelled_scans = 11;
  for (int64_t step = 0; step < 20; ++step) {
    for (int slot = 0; slot < 3; ++slot) {
      const SlotPlan p = planSlot(o, step, slot);
      EXPECT_EQ(p.domain, SampleDomain::kLabelled);
      EXPECT_EQ(p.scan, scanIndexFor(7, step, 3, slot, 11));
      // The seed plain training has always augmented this slot with.
      EXPECT_EQ(p.augmentation_seed,
                7ull ^ (static_cast<uint64_t>(step) * 7919ull + slot) * 0x9E3779B97F4A7C15ull);
      EXPECT_FALSE(p.mixed);
      EXPECT_FALSE(p.drop_remission);
    }
  }
}

TEST(BatchComposition, PseudoOnlyStepsFirstThenTheRatio) {
  BatchCompositionOptions o;
  o.batch_size = 2;
  o.labelled_scans = 5;
  o.pseudo_scans = 3;
  o.pseudo_only_steps = 4;
  o.pseudo_ratio = 0.5;
  for (int64_t step = 0; step < 10; ++step) {
    for (int slot = 0; slot < 2; ++slot) {
      const SlotPlan p = planSlot(o, step, slot);
      const bool pseudo = step < 4 || slot == 1;
      EXPECT_EQ(p.domain, pseudo ? SampleDomain::kPseudo : SampleDomain::kLabelled);
      EXPECT_LT(p.scan, pseudo ? 3u : 5u);
      EXPECT_EQ(p.scan, scanIndexFor(o.seed, step, 2, slot, pseudo ? 3 : 5));
    }
  }
}

TEST(BatchComposition, MixingAndDropoutHappenAtTheirProbabilitiesAndRepeatExactly) {
  BatchCompositionOptions o;
  o.seed = 3;
  o.batch_size = 4;
  o.labelled_scans = 9;
  o.pseudo_scans = 4;
  o.pseudo_ratio = 0.5;
  o.mixing.mode = MixMode::kLaserMix;
  o.mixing.probability = 0.3;
  o.remission_dropout = 0.2;
  int mixed = 0, dropped = 0, parity_one = 0;
  const int steps = 1000;
  for (int64_t step = 0; step < steps; ++step) {
    for (int slot = 0; slot < 4; ++slot) {
      const SlotPlan p = planSlot(o, step, slot);
      const SlotPlan again = planSlot(o, step, slot);
      EXPECT_EQ(p.mixed, again.mixed);
      EXPECT_EQ(p.partner, again.partner);
      EXPECT_EQ(p.drop_remission, again.drop_remission);
      mixed += p.mixed;
      dropped += p.drop_remission;
      if (p.mixed) {
        parity_one += p.partner_parity;
        EXPECT_LT(p.partner, p.domain == SampleDomain::kPseudo ? 9u : 4u);
      }
    }
  }
  // 4000 draws: a binomial's standard deviation is under 30, so +-100 is over 3 sigma; the
  // draws are deterministic, so this cannot flicker.
  EXPECT_NEAR(mixed, 0.3 * 4000, 100);
  EXPECT_NEAR(dropped, 0.2 * 4000, 100);
  EXPECT_NEAR(parity_one, mixed / 2.0, 60);
  o.remission_dropout = 1.0;
  o.mixing.probability = 0.0;
  for (int slot = 0; slot < 4; ++slot) {
    EXPECT_TRUE(planSlot(o, 5, slot).drop_remission);
    EXPECT_FALSE(planSlot(o, 5, slot).mixed);
  }
  // Pasting things mixes only the real (pseudo) slots, always with a simulated partner.
  o.mixing.mode = MixMode::kThings;
  o.mixing.probability = 1.0;
  for (int64_t step = 0; step < 20; ++step) {
    for (int slot = 0; slot < 4; ++slot) {
      const SlotPlan p = planSlot(o, step, slot);
      EXPECT_EQ(p.mixed, p.domain == SampleDomain::kPseudo);
      if (p.mixed) {
        EXPECT_LT(p.partner, 9u);
      }
    }
  }
}

// The weighted log loss and Lovasz-Softmax with some pixels unlabelled (0) equal the losses of
// the same logits with those pixels removed, and no gradient reaches the unlabelled pixels,
// however confidently wrong the network is there.
TEST(IgnoredPixels, SemanticLossesEqualThoseWithTheIgnoredPixelsRemoved) {
  torch::manual_seed(5);
  const int64_t B = 2, C = 5, H = 4, W = 6;
  auto logits = torch::randn({B, C, H, W}, torch::requires_grad());
  auto target = torch::randint(1, C, {B, H, W}, torch::kLong);
  const auto ignored = torch::rand({B, H, W}) < 0.35;
  target.masked_fill_(ignored, 0);
  const auto weights = torch::tensor({0.f, 0.5f, 1.f, 2.f, 1.5f});
  // Removed: the kept pixels as one 1 x C x 1 x K image.
  const auto kept = ignored.logical_not().view({-1}).nonzero().squeeze(1);
  ASSERT_GT(kept.numel(), 5);
  ASSERT_LT(kept.numel(), B * H * W);
  auto removedOf = [&](const torch::Tensor& x) {
    return x.permute({1, 0, 2, 3}).reshape({C, -1}).index_select(1, kept).view({1, C, 1, -1});
  };
  const auto removed_target = target.view({-1}).index_select(0, kept).view({1, 1, -1});

  for (int term = 0; term < 2; ++term) {
    auto lossOf = [&](const torch::Tensor& l, const torch::Tensor& t) {
      return term == 0 ? weightedLogLoss(l, t, weights) : lovaszSoftmax(torch::softmax(l, 1), t);
    };
    const auto with = lossOf(logits, target);
    const auto grad_with = torch::autograd::grad({with}, {logits})[0];
    const auto without = lossOf(removedOf(logits), removed_target);
    const auto grad_without = torch::autograd::grad({without}, {logits})[0];
    EXPECT_NEAR(with.item<double>(), without.item<double>(), 1e-6) << "term " << term;
    EXPECT_TRUE(torch::allclose(grad_with, grad_without, 1e-6, 1e-7)) << "term " << term;
    EXPECT_EQ(grad_with.permute({0, 2, 3, 1}).index({ignored}).abs().max().item<float>(), 0.f);
  }
  // Independently: the log loss is the mean of w_t * -log softmax_t over the kept pixels.
  const auto log_p = torch::log_softmax(logits.detach(), 1);
  double sum = 0;
  int64_t n = 0;
  for (int64_t b = 0; b < B; ++b)
    for (int64_t y = 0; y < H; ++y)
      for (int64_t x = 0; x < W; ++x) {
        const int64_t t = target[b][y][x].item<int64_t>();
        if (t == 0) continue;
        sum += weights[t].item<double>() * -log_p[b][t][y][x].item<double>();
        ++n;
      }
  EXPECT_NEAR(weightedLogLoss(logits, target, weights).item<double>(), sum / n, 1e-5);
}

TEST(IgnoredPixels, IgnoredShareOfBoxesEqualsCountingPixels) {
  torch::manual_seed(2);
  const int64_t H = 7, W = 11;
  const auto ignore = torch::rand({H, W}) < 0.4;
  const auto boxes = torch::tensor({0.f,  0.f,  11.f, 7.f,   // whole image
                                    2.3f, 1.5f, 5.2f, 4.0f,  // fractional edges
                                    -3.f, -2.f, 2.f,  3.f,   // clipped
                                    9.5f, 6.2f, 20.f, 9.f,   // mostly outside
                                    12.f, 0.f,  14.f, 3.f})  // outside: share 0
                         .view({-1, 4});
  const auto share = ignoredShare(boxes, ignore);
  for (int64_t i = 0; i < boxes.size(0); ++i) {
    const auto c0 = std::clamp<int64_t>(std::floor(boxes[i][0].item<float>()), 0, W);
    const auto r0 = std::clamp<int64_t>(std::floor(boxes[i][1].item<float>()), 0, H);
    const auto c1 = std::clamp<int64_t>(std::ceil(boxes[i][2].item<float>()), 0, W);
    const auto r1 = std::clamp<int64_t>(std::ceil(boxes[i][3].item<float>()), 0, H);
    int count = 0, area = 0;
    for (int64_t r = r0; r < r1; ++r)
      for (int64_t c = c0; c < c1; ++c) {
        ++area;
        count += ignore[r][c].item<bool>();
      }
    EXPECT_NEAR(share[i].item<double>(), area ? double(count) / area : 0.0, 1e-12) << "box " << i;
  }
}

TEST(IgnoredPixels, NegativesOverUnlabelledPixelsAreNotSampledPositivesStay) {
  auto ignore = torch::zeros({8, 8}, torch::kBool);
  ignore.slice(0, 0, 4).slice(1, 0, 4).fill_(true);       // top-left quarter left unlabelled
  const auto boxes = torch::tensor({0.f, 0.f, 4.f, 4.f,   // all ignored, negative
                                    0.f, 0.f, 4.f, 4.f,   // all ignored, positive
                                    4.f, 4.f, 8.f, 8.f,   // none ignored, negative
                                    0.f, 0.f, 8.f, 4.f,   // half ignored (not more), negative
                                    0.f, 0.f, 4.f, 4.f})  // all ignored, already ignored
                         .view({-1, 4});
  const auto labels = torch::tensor({0, 1, 0, 0, -1}, torch::kLong);
  EXPECT_TRUE(ignoreNegativesOver(labels, boxes, ignore, 0.5)
                  .equal(torch::tensor({-1, 1, 0, 0, -1}, torch::kLong)));
  EXPECT_TRUE(ignoreNegativesOver(labels, boxes, torch::Tensor(), 0.5).equal(labels));
}

// Remission dropout gives exactly the sample of the scan without remission, whose occupied
// pixels carry the normalised 0 (-mean / std), as prediction of an x y z scan sees it.
TEST(RemissionDropout, TheSampleIsThatOfTheScanWithoutRemission) {
  LPS_REQUIRE_SHARED_DATA();
  ScanEntry entry;
  entry.scan_path = test::sharedData("semantickitti/sequences/00/velodyne/000000.bin");
  entry.label_path = test::sharedData("semantickitti/sequences/00/labels/000000.label");
  auto scan = SemanticKittiDataset::loadScan(entry);
  ASSERT_TRUE(scan) << scan.message();
  auto labels = SemanticKittiDataset::loadLabels(entry, scan->size());
  ASSERT_TRUE(labels);
  const auto schema = *LabelSchema::load(defaultSchemaPath());
  SampleRecipe recipe{test::tinyArchitecture(),
                      {10.f, 0.3f, 0.f, 0.f, -1.f},
                      {12.f, 0.15f, 10.f, 10.f, 1.f},
                      false,
                      {}};
  recipe.config.setInputSize(64, 512);  // the projection's size: no resize blends pixels
  const auto kept = makeTrainingSample(*scan, *labels, schema, recipe, 1, false);
  const auto dropped = makeTrainingSample(*scan, *labels, schema, recipe, 1, true);
  const auto stripped = makeTrainingSample(withoutRemission(*scan), *labels, schema, recipe, 1);
  EXPECT_TRUE(dropped.input.equal(stripped.input));
  const auto occupied = dropped.occupied;
  ASSERT_GT(occupied.sum().item<int64_t>(), 10000);
  const auto intensity = dropped.input[1];
  EXPECT_TRUE(torch::allclose(intensity.masked_select(occupied),
                              torch::full({occupied.sum().item<int64_t>()}, -0.3f / 0.15f)));
  EXPECT_EQ(intensity.masked_select(occupied.logical_not()).abs().max().item<float>(), 0.f);
  EXPECT_FALSE(kept.input[1].equal(intensity));  // the real scan has remission
  for (int c : {0, 2, 3, 4}) EXPECT_TRUE(dropped.input[c].equal(kept.input[c])) << "channel " << c;
  EXPECT_TRUE(dropped.semantic.equal(kept.semantic));
  EXPECT_TRUE(dropped.occupied.equal(kept.occupied));
}

// DATASET/sequences/00/{velodyne,labels}/000000: the real scan, with its labels or all zero.
std::string linkScan(const std::string& root, bool unlabelled) {
  const fs::path seq = fs::path(root) / "sequences" / "00";
  fs::create_directories(seq / "velodyne");
  fs::create_directories(seq / "labels");
  fs::create_symlink(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"),
                     seq / "velodyne" / "000000.bin");
  const std::string labels = (seq / "labels" / "000000.label").string();
  if (unlabelled) {
    std::ofstream out(labels, std::ios::binary);
    const std::vector<uint32_t> zeros(124668, 0);
    out.write(reinterpret_cast<const char*>(zeros.data()), zeros.size() * sizeof(uint32_t));
  } else {
    fs::create_symlink(test::sharedData("semantickitti/sequences/00/labels/000000.label"), labels);
  }
  return root;
}

// The loader end to end: half the batch from the pseudo set, LaserMix on every slot; the
// pseudo scan's labels are all 0, so the mixed slots' labels are 0 exactly in the pseudo rows.
TEST(AdaptationLoader, MixedBatchesTakeLabelsWithTheirRows) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  auto labelled = SemanticKittiDataset::open(linkScan(dir.file("sim"), false), {});
  auto pseudo = SemanticKittiDataset::open(linkScan(dir.file("real"), true), {});
  ASSERT_TRUE(labelled && pseudo);
  const auto schema = *LabelSchema::load(defaultSchemaPath());
  SampleRecipe recipe{test::tinyArchitecture(), {}, {1, 1, 1, 1, 1}, false, {}};
  BatchCompositionOptions o;
  o.pseudo_ratio = 0.5;
  o.mixing.mode = MixMode::kLaserMix;
  o.mixing.probability = 1.0;
  o.mixing.bands = 4;
  SampleLoader loader({labelled->allScans(), pseudo->allScans()}, schema, recipe, 2, o, 0, 0);
  o.batch_size = 2;
  o.labelled_scans = 1;
  o.pseudo_scans = 1;
  const auto plain = makeTrainingSample(
      *SemanticKittiDataset::loadScan(labelled->allScans()[0]),
      *SemanticKittiDataset::loadLabels(labelled->allScans()[0], 124668), schema, recipe, 0);
  const int64_t h = recipe.config.input_height;
  const auto bands = rowBands(h, 4);
  for (int64_t step = 0; step < 3; ++step) {
    const TrainingBatch batch = loader.make(step);
    ASSERT_TRUE(batch.error.empty()) << batch.error;
    for (int slot = 0; slot < 2; ++slot) {
      const SlotPlan p = planSlot(o, step, slot);
      ASSERT_TRUE(p.mixed);
      EXPECT_EQ(p.domain, slot == 1 ? SampleDomain::kPseudo : SampleDomain::kLabelled);
      for (int64_t r = 0; r < h; ++r) {
        const bool from_pseudo = (bands[r] % 2 == p.partner_parity) == (slot == 0);
        const auto row = batch.semantic[slot][r];
        if (from_pseudo) {
          EXPECT_EQ(row.abs().max().item<int64_t>(), 0) << "slot " << slot << " row " << r;
        } else {
          EXPECT_TRUE(row.equal(plain.semantic[r])) << "slot " << slot << " row " << r;
        }
      }
      EXPECT_TRUE(batch.occupied[slot].equal(batch.range[slot][0] > 0));
    }
  }
}

// A real x y z scan mixed with a simulated one: neither keeps its remission, or the network could
// tell real pixels from simulated ones by it; unmixed, the scan with remission keeps it.
TEST(AdaptationLoader, AMixWithAScanWithoutRemissionDropsTheOthersToo) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  auto labelled = SemanticKittiDataset::open(linkScan(dir.file("sim"), false), {});
  const fs::path real = fs::path(dir.file("real")) / "sequences" / "00";
  fs::create_directories(real / "velodyne");
  fs::create_directories(real / "labels");
  const std::string pcd =
      test::sharedData("semantickitti_seq00_run/sequences/00/velodyne/000003.pcd");
  fs::create_symlink(pcd, real / "velodyne" / "000003.pcd");
  ScanEntry probe;
  probe.scan_path = pcd;
  const auto pcd_scan = SemanticKittiDataset::loadScan(probe);
  ASSERT_TRUE(pcd_scan);
  ASSERT_FALSE(hasRemission(*pcd_scan));
  {
    std::ofstream out(real / "labels" / "000003.label", std::ios::binary);
    const std::vector<uint32_t> zeros(pcd_scan->size(), 0);
    out.write(reinterpret_cast<const char*>(zeros.data()), zeros.size() * sizeof(uint32_t));
  }
  auto pseudo = SemanticKittiDataset::open(dir.file("real"), {});
  ASSERT_TRUE(labelled && pseudo);
  const auto schema = *LabelSchema::load(defaultSchemaPath());
  SampleRecipe recipe{
      test::tinyArchitecture(), {0.f, 0.3f, 0.f, 0.f, 0.f}, {1.f, 0.15f, 1.f, 1.f, 1.f}, false, {}};
  recipe.config.setInputSize(64, 512);  // no resize: occupied pixels keep exact values
  for (const double probability : {1.0, 0.0}) {
    BatchCompositionOptions o;
    o.pseudo_ratio = 0.5;
    o.mixing.mode = MixMode::kLaserMix;
    o.mixing.probability = probability;
    SampleLoader loader({labelled->allScans(), pseudo->allScans()}, schema, recipe, 2, o, 0, 0);
    const TrainingBatch batch = loader.make(0);
    ASSERT_TRUE(batch.error.empty()) << batch.error;
    for (int slot = 0; slot < 2; ++slot) {
      const auto occupied = batch.occupied[slot];
      const auto intensity = batch.input[slot][1].masked_select(occupied);
      const bool stripped = torch::allclose(intensity, torch::full_like(intensity, -2.f));
      // Slot 0 is the simulated (.bin) scan, slot 1 the real PCD.
      EXPECT_EQ(stripped, probability == 1.0 || slot == 1)
          << "p " << probability << " slot " << slot;
    }
  }
}

TrainingOptions tinyAdaptationRun(const test::TempDir& dir, const std::string& out,
                                  int64_t iterations) {
  TrainingOptions o;
  o.architecture_json = test::tinyArchitecture().toJson();
  o.dataset = dir.file("sim");
  o.train_sequences = {"00"};
  o.pseudo_dataset = dir.file("real");
  o.pseudo_ratio = 0.5;
  o.mix = "lasermix";
  o.mix_probability = 0.7;
  o.remission_dropout = 0.5;
  o.out = dir.file(out);
  o.iterations = iterations;
  o.threads = 1;
  o.batch_size = 2;
  o.learning_rate = 0.01;
  o.warmup_iterations = 0;
  o.lr_drops = {};
  o.log_every = 1;
  o.checkpoint_every = 1000;
  return o;
}

// Mixing, the pseudo share and dropout derive from (seed, step): a resumed run goes on exactly.
TEST(AdaptationTraining, ResumeWithMixingAndDropoutGivesTheSameLosses) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  linkScan(dir.file("sim"), false);
  linkScan(dir.file("real"), true);
  const auto schema = *LabelSchema::load(defaultSchemaPath());
  std::map<int64_t, double> straight, resumed;
  auto a = train(tinyAdaptationRun(dir, "a.h5", 4), schema,
                 [&](const TrainingProgress& p) { straight[p.step] = p.total_loss; });
  ASSERT_TRUE(a) << a.message();
  for (const auto& [step, loss] : straight) EXPECT_TRUE(std::isfinite(loss)) << step;
  ASSERT_TRUE(train(tinyAdaptationRun(dir, "b.h5", 2), schema));
  auto o = tinyAdaptationRun(dir, "b.h5", 4);
  o.resume = checkpointPathFor(o.out);
  auto b = train(o, schema, [&](const TrainingProgress& p) { resumed[p.step] = p.total_loss; });
  ASSERT_TRUE(b) << b.message();
  ASSERT_EQ(resumed.size(), 2u);
  EXPECT_DOUBLE_EQ(resumed[3], straight[3]);
  EXPECT_DOUBLE_EQ(resumed[4], straight[4]);
}

TEST(AdaptationTraining, BadAdaptationOptionsAreReported) {
  test::TempDir dir;
  auto o = tinyAdaptationRun(dir, "m.h5", 1);
  o.pseudo_dataset.clear();
  auto r = train(o, *LabelSchema::load(defaultSchemaPath()));
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("--pseudo DIR"), std::string::npos) << r.message();
  o = tinyAdaptationRun(dir, "m.h5", 1);
  o.mix = "cutmix";
  r = train(o, *LabelSchema::load(defaultSchemaPath()));
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("cutmix"), std::string::npos);
}

ScanEntry runFrame(const std::string& frame) {
  ScanEntry e;
  e.scan_path = test::sharedData("semantickitti_seq00_run/sequences/00/velodyne/" + frame + ".pcd");
  return e;
}

// The run's frame 0 (x y z PCD) is the validation scan 00/000000 (KITTI .bin with remission).
TEST(HeldOutScans, AValidationScanIsRecognisedInAnotherFormatAndTrainingRefusesIt) {
  LPS_REQUIRE_SHARED_DATA();
  ScanEntry validation;
  validation.scan_path = test::sharedData("semantickitti/sequences/00/velodyne/000000.bin");
  const auto v = scanFingerprint(validation);
  ASSERT_TRUE(v) << v.message();
  EXPECT_EQ(v->size(), 64u);
  EXPECT_EQ(*scanFingerprint(runFrame("000000")), *v);
  EXPECT_NE(*scanFingerprint(runFrame("000003")), *v);
  const auto matches =
      findHeldOutScans({runFrame("000003"), runFrame("000001"), runFrame("000004")},
                       *allScansOf(test::sharedData("semantickitti")));
  ASSERT_TRUE(matches);
  ASSERT_EQ(matches->size(), 1u);
  EXPECT_EQ(matches->front().scan_path, runFrame("000001").scan_path);
  EXPECT_EQ(matches->front().held_out_path,
            test::sharedData("semantickitti/sequences/00/velodyne/000001.bin"));

  // `lps train --held-out`: both sets hold the validation scan (the pseudo one unlabelled).
  test::TempDir dir;
  TrainingOptions o;
  o.architecture_json = test::tinyArchitecture().toJson();
  o.dataset = linkScan(dir.file("sim"), false);
  o.train_sequences = {"00"};
  o.pseudo_dataset = linkScan(dir.file("real"), true);
  o.pseudo_ratio = 0.5;
  o.out = dir.file("m.h5");
  o.iterations = 1;
  o.held_out = test::sharedData("semantickitti");
  const auto refused = train(o, *LabelSchema::load(defaultSchemaPath()));
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.message().find("is the held-out validation scan"), std::string::npos)
      << refused.message();
  EXPECT_FALSE(fs::exists(o.out));
}

}  // namespace
}  // namespace lps::inference

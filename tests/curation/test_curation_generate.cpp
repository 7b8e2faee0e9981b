// `lps pseudo generate` keeps the network's labels and per-point confidence: curating its output
// with its own thresholds gives back its labels, and a higher softmax threshold unlabels exactly
// the points a brute-force cut of the kept confidence does.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "model/curation/CurationSession.h"
#include "model/io/LabelFile.h"
#include "tests/support/RunCommand.h"

namespace lps {
namespace {

std::string generate(const test::TempDir& dir, const std::string& out) {
  const test::CommandResult r =
      test::runCommand(test::lpsBinary() + " pseudo generate --model " + dir.file("m.h5") +
                       " --dataset " + dir.file("sim") + " --out " + out + " --p-limit 50");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

TEST(CurationOfGeneratedSet, OwnThresholdsGiveItsLabelsAndAHigherSoftmaxCutsByConfidence) {
  test::TempDir dir;
  test::CommandResult r = test::runCommand(test::lpsBinary() + " simulate --out " +
                                           dir.file("sim") + " --sequences 08 --scans 1 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::runCommand(test::lpsBinary() + " model-init --out " + dir.file("m.h5") + " --seed 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string loose = generate(dir, dir.file("loose"));

  auto set = PseudoLabelSet::open(loose);
  ASSERT_TRUE(set) << set.message();
  ASSERT_EQ(set->scans().size(), 1u);
  ASSERT_TRUE(set->keepsNetworkOutput());
  EXPECT_EQ(set->generationThresholds().p_limit, 50u);
  auto inputs = set->loadInputs(0);
  ASSERT_TRUE(inputs) << inputs.message();
  CurationSession session(std::move(set.value()));
  // The generator's own thresholds give back its labels.
  auto same = session.preview(0);
  ASSERT_TRUE(same) << same.message();
  EXPECT_EQ(same->labels, *readLabelFile(session.set().scans()[0].labels_path));

  // A softmax threshold at the median confidence of the labelled points.
  std::vector<float> labelled;
  for (std::size_t i = 0; i < inputs->network.size(); ++i) {
    if (inputs->network.raw(i) != 0) labelled.push_back(inputs->confidence[i]);
  }
  ASSERT_FALSE(labelled.empty());
  std::nth_element(labelled.begin(), labelled.begin() + labelled.size() / 2, labelled.end());
  const double threshold = labelled[labelled.size() / 2];
  session.setThresholds(CurationThresholds().pLimit(50).softmaxThreshold(threshold));
  auto curated = session.preview(0);
  ASSERT_TRUE(curated) << curated.message();
  // Brute force: labelled points below the threshold become 0, then candidates left with fewer
  // than 50 points of their id and class go.
  PanopticLabels expected = inputs->network;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (expected.raw(i) != 0 && inputs->confidence[i] < threshold) expected.set(i, 0u);
  }
  for (const PseudoCandidate& c : session.set().scans()[0].candidates) {
    std::vector<std::size_t> own;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      if (expected.instance(i) == c.instance_id && expected.semantic(i) == c.raw_class) {
        own.push_back(i);
      }
    }
    if (own.size() < 50) {
      for (std::size_t i : own) expected.set(i, 0u);
    }
  }
  EXPECT_EQ(curated->labels, expected);
  EXPECT_GT(curated->points_below_softmax, 0);
  EXPECT_NE(curated->labels, same->labels);
}

}  // namespace
}  // namespace lps

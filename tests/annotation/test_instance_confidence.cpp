// The instance panel's mean confidence per instance, by hand and against the brute force of every
// point tested against every instance.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model/annotation/InstanceConfidence.h"
#include "model/annotation/InstanceIds.h"
#include "tests/annotation/AnnotationFixtures.h"

namespace lps {
namespace {

using test::L;

// The brute force the instance panel used to run: every point against every instance.
std::vector<double> bruteForceMeans(const PanopticLabels& labels,
                                    const std::vector<InstanceSummary>& instances,
                                    const std::vector<float>& confidence) {
  std::vector<double> sum(instances.size(), 0.0), count(instances.size(), 0.0);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    for (std::size_t k = 0; k < instances.size(); ++k) {
      if (isInstanceMember(labels.raw(i), instances[k].ref)) {
        sum[k] += confidence[i];
        count[k] += 1;
      }
    }
  }
  std::vector<double> mean(instances.size());
  for (std::size_t k = 0; k < instances.size(); ++k) mean[k] = sum[k] / count[k];
  return mean;
}

TEST(MeanInstanceConfidence, HandWorkedMeansPerInstanceAndIdSpace) {
  // Car 1 (raw 10) and moving car 1 (raw 252) are one instance; person 1 is another.
  const PanopticLabels labels(
      std::vector<uint32_t>{L(10, 1), L(252, 1), L(30, 1), L(30, 1), L(40, 0), L(10, 2)});
  const std::vector<float> confidence = {0.2f, 0.4f, 0.9f, 0.7f, 0.1f, 0.5f};
  const auto instances = listInstances(labels);
  ASSERT_EQ(instances.size(), 3u);  // car space: ids 1, 2; person space: id 1
  const std::vector<double> mean = meanInstanceConfidence(labels, instances, confidence);
  ASSERT_EQ(mean.size(), 3u);
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const InstanceRef& ref = instances[k].ref;
    const double expected = ref.semantic == 30 ? (0.9 + 0.7) / 2
                            : ref.id == 1      ? (0.2 + 0.4) / 2
                                               : 0.5;
    EXPECT_NEAR(mean[k], expected, 1e-7) << ref.semantic << " " << ref.id;
  }
  EXPECT_TRUE(meanInstanceConfidence(labels, instances, {}).empty());
  EXPECT_TRUE(meanInstanceConfidence(labels, instances, {0.5f}).empty());
  // An instance the labels do not hold has no mean.
  const auto none = meanInstanceConfidence(labels, {InstanceSummary{{10, 9}}}, confidence);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_TRUE(std::isnan(none[0]));
}

TEST(MeanInstanceConfidence, EqualsTheBruteForceOnRandomLabels) {
  std::mt19937 rng(3);
  const uint32_t classes[] = {0, 10, 252, 30, 40, 18, 258};  // 258: moving truck (space 18)
  std::uniform_int_distribution<int> cls(0, 6), id(0, 12);
  std::uniform_real_distribution<float> conf(0.f, 1.f);
  std::vector<uint32_t> raw(3000);
  std::vector<float> confidence(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const uint32_t semantic = classes[cls(rng)];
    raw[i] = L(semantic, semantic == 0 || semantic == 40 ? 0 : id(rng));
    confidence[i] = conf(rng);
  }
  const PanopticLabels labels(raw);
  const auto instances = listInstances(labels);
  ASSERT_GT(instances.size(), 20u);
  const auto expected = bruteForceMeans(labels, instances, confidence);
  const auto mean = meanInstanceConfidence(labels, instances, confidence);
  ASSERT_EQ(mean.size(), expected.size());
  for (std::size_t k = 0; k < mean.size(); ++k) EXPECT_EQ(mean[k], expected[k]) << k;
}

}  // namespace
}  // namespace lps

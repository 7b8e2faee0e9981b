// Per-point error classes: a hand-worked example, and a brute-force comparison on simulated
// scans through the review session.

#include <gtest/gtest.h>

#include "model/io/ResourcePaths.h"
#include "model/review/ReviewSession.h"
#include "tests/review/ReviewTestData.h"

namespace lps {
namespace {

LabelSchema schema() { return *LabelSchema::load(defaultSchemaPath()); }

TEST(PointErrorMap, HandWorkedExampleWithBaseline) {
  // raw ids: 0 unlabelled (ignored), 10 car, 40 road, 70 vegetation, 9999 unknown.
  const PanopticLabels gt(
      std::vector<uint32_t>{0, 10, 10, 40, 40, 70, 9999, PanopticLabels::compose(10, 3)});
  const PanopticLabels pred(
      std::vector<uint32_t>{40, 10, 40, 40, 70, 70, 40, PanopticLabels::compose(10, 7)});
  const PanopticLabels base(std::vector<uint32_t>{40, 40, 40, 40, 40, 10, 40, 10});
  auto map = classifyPointErrors(gt, pred, &base, schema());
  ASSERT_TRUE(map) << map.message();
  using E = PointError;
  // The instance id does not make a point wrong: the map is about classes.
  const std::vector<E> expected = {E::kIgnored, E::kFixed, E::kWrong,   E::kCorrect,
                                   E::kWrong,   E::kFixed, E::kIgnored, E::kCorrect};
  EXPECT_EQ(map->points, expected);
  EXPECT_EQ(map->counts.ignored, 2);
  EXPECT_EQ(map->counts.fixed, 2);
  EXPECT_EQ(map->counts.wrong, 2);
  EXPECT_EQ(map->counts.correct, 2);
  // Without a baseline nothing is fixed.
  auto alone = classifyPointErrors(gt, pred, nullptr, schema());
  ASSERT_TRUE(alone);
  EXPECT_EQ(alone->counts.fixed, 0);
  EXPECT_EQ(alone->counts.correct, 4);
  const std::vector<Rgb> colours = errorMapColours(*map);
  EXPECT_EQ(colours[1], ErrorMapColours().fixed);
  EXPECT_EQ(colours[2], ErrorMapColours().wrong);
  EXPECT_FALSE(classifyPointErrors(gt, PanopticLabels(3), nullptr, schema()));
  const PanopticLabels short_base(3);
  EXPECT_FALSE(classifyPointErrors(gt, pred, &short_base, schema()));
}

TEST(PointErrorMap, SessionMapsEqualABruteForceComparison) {
  test::TempDir dir;
  const test::ReviewData data = test::makeReviewData(dir, 2);
  const LabelSchema s = schema();
  auto session = ReviewSession::open(ReviewOptions()
                                         .datasetPath(data.dataset)
                                         .predictionsPath(data.predictions)
                                         .baselinePath(data.baseline)
                                         .borderIoU(false),
                                     s);
  ASSERT_TRUE(session) << session.message();
  for (std::size_t k = 0; k < session->scans().size(); ++k) {
    const ReviewedScan& scan = session->scans()[k];
    auto gt = readLabelFile(scan.pair.gt_path);
    auto pred = readLabelFile(scan.pair.pred_path);
    auto base = readLabelFile(scan.baseline_path);
    ASSERT_TRUE(gt && pred && base);
    auto map = session->errorMap(k);
    ASSERT_TRUE(map) << map.message();
    ASSERT_EQ(map->points.size(), gt->size());
    int64_t wrong = 0, fixed = 0;
    for (std::size_t i = 0; i < gt->size(); ++i) {
      // Unknown raw ids count as class 0, which SemanticKITTI ignores.
      const int truth = std::max(0, s.toLearning(gt->semantic(i)));
      const int p = std::max(0, s.toLearning(pred->semantic(i)));
      const int b = std::max(0, s.toLearning(base->semantic(i)));
      PointError expected = PointError::kCorrect;
      if (truth == 0) {
        expected = PointError::kIgnored;
      } else if (p != truth) {
        expected = PointError::kWrong;
      } else if (b != truth) {
        expected = PointError::kFixed;
      }
      wrong += expected == PointError::kWrong;
      fixed += expected == PointError::kFixed;
      ASSERT_EQ(map->points[i], expected) << "point " << i;
    }
    EXPECT_GT(wrong, 0);
    EXPECT_GT(fixed, 0);
  }
}

}  // namespace
}  // namespace lps

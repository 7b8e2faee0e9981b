// The tallies that shards of `lps pseudo search` exchange: shards counted at their scans'
// positions, written as text, read back and merged in any order give every grid point the
// tallies, scores and best setting of one process counting the scans one after another.

#include <gtest/gtest.h>

#include "inference/pseudo/PseudoSearchTallies.h"
#include "model/io/ResourcePaths.h"
#include "model/metrics/PanopticEvaluator.h"
#include "tests/jobs/RandomTallies.h"

namespace lps::inference {
namespace {

LabelSchema kittiSchema() {
  auto schema = LabelSchema::load(defaultSchemaPath());
  EXPECT_TRUE(schema) << schema.message();
  return *schema;
}

// Two grid points; each sees other predictions of the same scans (another seed of noise).
const std::vector<ControlParameters>& gridPoints() {
  static const std::vector<ControlParameters> points = {
      ControlParameters().setConfidenceThreshold(0.1),
      ControlParameters().setConfidenceThreshold(0.2)};
  return points;
}

constexpr std::size_t kScans = 7;

std::vector<std::vector<test::LabelledScan>> scansPerPoint() {
  return {test::randomScans(kScans, 11), test::randomScans(kScans, 12)};
}

// One process, as the search counted before sharding: every scan appended in order.
std::vector<PanopticCounts> singleProcess(const LabelSchema& schema) {
  const PanopticEvaluator evaluator(schema);
  std::vector<PanopticCounts> counts;
  for (const auto& scans : scansPerPoint()) {
    PanopticCounts whole(schema.numLearningClasses());
    for (const test::LabelledScan& s : scans) {
      auto scan = evaluator.countScan(s.gt, s.pred);
      EXPECT_TRUE(scan) << scan.message();
      EXPECT_TRUE(whole.merge(*scan));
    }
    counts.push_back(whole);
  }
  return counts;
}

// Shard `shard` as a rank counts it (searchShard's accumulation), as text.
std::string shardText(const LabelSchema& schema, const ShardSpec& shard) {
  const PanopticEvaluator evaluator(schema);
  PseudoSearchTallies t;
  t.schema_name = schema.name();
  t.min_points = evaluator.options().min_points;
  t.search_scans = kScans;
  t.grid_key = controlGridKey(gridPoints());
  t.detection_runs = shard.index + 1;
  t.network_seconds = 0.25 * (shard.index + 1);
  const auto per_point = scansPerPoint();
  for (const auto& scans : per_point) {
    PanopticCounts counts(schema.numLearningClasses());
    for (std::size_t i : shardPositions(kScans, shard)) {
      auto scan = evaluator.countScan(scans[i].gt, scans[i].pred);
      EXPECT_TRUE(scan) << scan.message();
      EXPECT_TRUE(counts.merge(scan->atScanPosition(static_cast<int64_t>(i))));
    }
    t.counts.push_back(counts);
    t.seconds.push_back(0.1 * (shard.index + 1));
  }
  return serialiseSearchTallies(t);
}

TEST(PseudoSearchTallies, ShardsMergedInAnyOrderGiveOneProcessesScoresBitForBit) {
  const LabelSchema schema = kittiSchema();
  const std::vector<PanopticCounts> single = singleProcess(schema);
  auto whole = parseSearchTallies(shardText(schema, {2, 3}), "shard 2");
  ASSERT_TRUE(whole) << whole.message();
  EXPECT_FALSE(searchTalliesComplete(*whole));
  for (int k : {0, 1}) {
    auto part = parseSearchTallies(shardText(schema, {k, 3}), "shard " + std::to_string(k));
    ASSERT_TRUE(part) << part.message();
    ASSERT_TRUE(mergeSearchTallies(*whole, *part, "shard " + std::to_string(k)));
  }
  ASSERT_TRUE(searchTalliesComplete(*whole));
  EXPECT_EQ(whole->detection_runs, 1 + 2 + 3);
  EXPECT_DOUBLE_EQ(whole->network_seconds, 0.25 + 0.5 + 0.75);
  ASSERT_EQ(whole->counts.size(), 2u);
  std::vector<GridPointScore> merged_scores, single_scores;
  for (std::size_t p = 0; p < 2; ++p) {
    test::expectSameCounts(whole->counts[p], single[p]);
    merged_scores.push_back(scoreGridPoint(gridPoints()[p], whole->counts[p], schema, 0.0));
    single_scores.push_back(scoreGridPoint(gridPoints()[p], single[p], schema, 0.0));
    EXPECT_GT(single_scores[p].tp, 0) << "the test needs true positives";
    EXPECT_EQ(merged_scores[p].tp, single_scores[p].tp);
    EXPECT_EQ(merged_scores[p].fp, single_scores[p].fp);
    EXPECT_EQ(merged_scores[p].fn, single_scores[p].fn);
    EXPECT_TRUE(test::sameBits(merged_scores[p].pq, single_scores[p].pq));
    EXPECT_TRUE(test::sameBits(merged_scores[p].objective, single_scores[p].objective));
    EXPECT_DOUBLE_EQ(whole->seconds[p], 0.1 + 0.2 + 0.3);
  }
  EXPECT_NE(single_scores[0].pq, single_scores[1].pq) << "the points must differ";
  EXPECT_EQ(bestGridPoint(merged_scores), bestGridPoint(single_scores));
}

TEST(PseudoSearchTallies, RoundTripIsExactAndBadTextIsAnErrorNamingTheSource) {
  const LabelSchema schema = kittiSchema();
  const std::string text = shardText(schema, {0, 2});
  auto parsed = parseSearchTallies(text, "rank 0");
  ASSERT_TRUE(parsed) << parsed.message();
  EXPECT_EQ(serialiseSearchTallies(*parsed), text);
  for (std::size_t cut : {std::size_t{10}, text.size() / 2, text.size() - 1}) {
    auto truncated = parseSearchTallies(text.substr(0, cut), "part.tallies");
    ASSERT_FALSE(truncated) << cut;
    EXPECT_NE(truncated.message().find("part.tallies"), std::string::npos) << truncated.message();
  }
  EXPECT_FALSE(parseSearchTallies(text + "extra\n", "x"));
  EXPECT_FALSE(parseSearchTallies("lps-panoptic-tallies 1\n", "x"));
}

TEST(PseudoSearchTallies, MergeRefusesTheSameShardTwiceAndAnotherGrid) {
  const LabelSchema schema = kittiSchema();
  auto whole = parseSearchTallies(shardText(schema, {0, 2}), "a");
  ASSERT_TRUE(whole);
  auto same = parseSearchTallies(shardText(schema, {0, 2}), "b");
  ASSERT_TRUE(same);
  const Status twice = mergeSearchTallies(*whole, *same, "b");
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.message().find("already counted"), std::string::npos) << twice.message();

  auto other = parseSearchTallies(shardText(schema, {1, 2}), "c");
  ASSERT_TRUE(other);
  other->grid_key = controlGridKey({ControlParameters()});
  EXPECT_NE(other->grid_key, whole->grid_key);
  const Status grid = mergeSearchTallies(*whole, *other, "c");
  ASSERT_FALSE(grid);
  EXPECT_NE(grid.message().find("another grid"), std::string::npos) << grid.message();
}

TEST(PseudoSearchTallies, GridKeyChangesWithAnySettingAndItsOrder) {
  const auto& points = gridPoints();
  EXPECT_EQ(controlGridKey(points), controlGridKey(points));
  EXPECT_NE(controlGridKey(points), controlGridKey({points[1], points[0]}));
  EXPECT_NE(controlGridKey(points),
            controlGridKey({points[0], ControlParameters(points[1]).setSoftmaxThreshold(0.51)}));
}

}  // namespace
}  // namespace lps::inference

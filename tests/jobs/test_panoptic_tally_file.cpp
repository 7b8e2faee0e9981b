// Panoptic tallies written by one shard and read by another process: exact round trip, and
// shards merged in any order give the figures of one single pass, bit for bit.

#include <gtest/gtest.h>

#include "model/io/ResourcePaths.h"
#include "model/jobs/PanopticTallyFile.h"
#include "model/jobs/ShardSpec.h"
#include "model/metrics/PanopticEvaluator.h"
#include "tests/jobs/RandomTallies.h"

namespace lps {
namespace {

LabelSchema kittiSchema() {
  auto schema = LabelSchema::load(defaultSchemaPath());
  EXPECT_TRUE(schema) << schema.message();
  return *schema;
}

using test::expectSameCounts;
using test::LabelledScan;
using test::randomScans;
using test::sameBits;

void expectSameFigures(const PanopticScores& a, const PanopticScores& b) {
  EXPECT_TRUE(sameBits(a.pq, b.pq)) << a.pq << " vs " << b.pq;
  EXPECT_TRUE(sameBits(a.sq, b.sq)) << a.sq << " vs " << b.sq;
  EXPECT_TRUE(sameBits(a.rq, b.rq));
  EXPECT_TRUE(sameBits(a.miou, b.miou));
  EXPECT_TRUE(sameBits(a.pq_dagger, b.pq_dagger));
  EXPECT_TRUE(sameBits(a.pq_things, b.pq_things));
  EXPECT_TRUE(sameBits(a.pq_stuff, b.pq_stuff));
  ASSERT_EQ(a.classes.size(), b.classes.size());
  for (std::size_t c = 0; c < a.classes.size(); ++c) {
    EXPECT_TRUE(sameBits(a.classes[c].sq, b.classes[c].sq)) << a.classes[c].name;
    EXPECT_TRUE(sameBits(a.classes[c].iou, b.classes[c].iou)) << a.classes[c].name;
    EXPECT_EQ(a.classes[c].tp, b.classes[c].tp) << a.classes[c].name;
    EXPECT_EQ(a.classes[c].fp, b.classes[c].fp) << a.classes[c].name;
    EXPECT_EQ(a.classes[c].fn, b.classes[c].fn) << a.classes[c].name;
  }
  EXPECT_EQ(a.scans, b.scans);
}

PanopticTallies talliesOf(const PanopticEvaluator& e, int64_t evaluation_scans) {
  return PanopticTallies{e.schema().name(), e.options().min_points, evaluation_scans, e.counts()};
}

// The single pass: every scan in order.
PanopticEvaluator singlePass(const LabelSchema& schema, const std::vector<LabelledScan>& scans) {
  PanopticEvaluator e(schema);
  for (const LabelledScan& s : scans) EXPECT_TRUE(e.addScan(s.gt, s.pred));
  return e;
}

// Shard k of n as a separate process would count it, written out as text.
std::string shardText(const LabelSchema& schema, const std::vector<LabelledScan>& scans,
                      const ShardSpec& shard) {
  PanopticEvaluator e(schema);
  for (std::size_t i : shardPositions(scans.size(), shard)) {
    EXPECT_TRUE(e.addScan(scans[i].gt, scans[i].pred, static_cast<int64_t>(i)));
  }
  return serialisePanopticTallies(talliesOf(e, static_cast<int64_t>(scans.size())));
}

TEST(PanopticTallyFile, RoundTripKeepsEveryCountAndBit) {
  const LabelSchema schema = kittiSchema();
  const auto scans = randomScans(5, 11);
  const PanopticEvaluator e = singlePass(schema, scans);
  ASSERT_FALSE(e.counts().unknown_gt_ids.empty()) << "the test should exercise unknown ids";
  double iou_sum = 0;
  for (int c = 0; c < schema.numLearningClasses(); ++c) iou_sum += e.counts().tpIouSum(c);
  ASSERT_GT(iou_sum, 0.0) << "the test should exercise TP IoU sums";

  const PanopticTallies written = talliesOf(e, 5);
  auto read = parsePanopticTallies(serialisePanopticTallies(written), "mem");
  ASSERT_TRUE(read) << read.message();
  EXPECT_EQ(read->schema_name, "semantic-kitti");
  EXPECT_EQ(read->min_points, 50);
  EXPECT_EQ(read->evaluation_scans, 5);
  EXPECT_TRUE(read->complete());
  expectSameCounts(read->counts, e.counts());
  // Text is a fixed point of the format.
  EXPECT_EQ(serialisePanopticTallies(*read), serialisePanopticTallies(written));
}

TEST(PanopticTallyFile, ShardsMergedInAnyOrderEqualOneSinglePass) {
  const LabelSchema schema = kittiSchema();
  const auto scans = randomScans(7, 23);
  const PanopticEvaluator single = singlePass(schema, scans);
  for (int n : {1, 2, 3, 7, 9}) {
    std::vector<std::string> texts;
    for (int k = 0; k < n; ++k) texts.push_back(shardText(schema, scans, ShardSpec{k, n}));
    // Merge back to front, so the order of the parts is not the order of the scans.
    std::optional<PanopticTallies> whole;
    for (int k = n - 1; k >= 0; --k) {
      auto part = parsePanopticTallies(texts[k], "shard " + std::to_string(k));
      ASSERT_TRUE(part) << part.message();
      EXPECT_EQ(part->complete(), n == 1);
      if (!whole) {
        whole = *part;
      } else {
        ASSERT_TRUE(mergePanopticTallies(*whole, *part, "shard"));
      }
    }
    ASSERT_TRUE(whole->complete()) << n;
    expectSameCounts(whole->counts, single.counts());
    expectSameFigures(panopticScores(whole->counts, schema), single.results());
  }
}

TEST(PanopticTallyFile, MergeRefusesTheSameShardTwiceAndOtherEvaluations) {
  const LabelSchema schema = kittiSchema();
  const auto scans = randomScans(4, 5);
  auto a = parsePanopticTallies(shardText(schema, scans, ShardSpec{0, 2}), "a");
  auto b = parsePanopticTallies(shardText(schema, scans, ShardSpec{1, 2}), "b");
  ASSERT_TRUE(a && b);
  PanopticTallies whole = *a;
  const Status twice = mergePanopticTallies(whole, *a, "a-again");
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.message().find("a-again"), std::string::npos) << twice.message();
  EXPECT_NE(twice.message().find("already counted"), std::string::npos) << twice.message();

  PanopticTallies other_points = *b;
  other_points.min_points = 15;
  EXPECT_FALSE(mergePanopticTallies(whole, other_points, "b"));
  PanopticTallies other_list = *b;
  other_list.evaluation_scans = 6;
  EXPECT_FALSE(mergePanopticTallies(whole, other_list, "b"));
  PanopticTallies other_schema = *b;
  other_schema.schema_name = "nuscenes";
  EXPECT_FALSE(mergePanopticTallies(whole, other_schema, "b"));
  EXPECT_FALSE(whole.complete());
  ASSERT_TRUE(mergePanopticTallies(whole, *b, "b"));
  EXPECT_TRUE(whole.complete());
}

TEST(PanopticTallyFile, DamagedTextIsAnErrorNamingTheSource) {
  const LabelSchema schema = kittiSchema();
  const auto scans = randomScans(2, 9);
  const std::string text = shardText(schema, scans, ShardSpec{0, 1});
  EXPECT_FALSE(parsePanopticTallies("hello\n", "x.tallies"));
  // Cut at every tenth byte (but never at the very end, which is whole).
  for (std::size_t cut = 0; cut + 2 < text.size(); cut += text.size() / 10 + 1) {
    auto r = parsePanopticTallies(text.substr(0, cut), "cut.tallies");
    ASSERT_FALSE(r) << "accepted a file cut at byte " << cut;
    EXPECT_NE(r.message().find("cut.tallies"), std::string::npos) << r.message();
  }
  std::string extra = text;
  extra.replace(extra.find("tp "), 3, "tp 1 ");
  EXPECT_FALSE(parsePanopticTallies(extra, "extra.tallies"));
}

}  // namespace
}  // namespace lps

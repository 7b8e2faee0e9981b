// --shard K/N: parsing, and that the shards of any N cover every scan exactly once.

#include <gtest/gtest.h>

#include <vector>

#include "model/jobs/ShardSpec.h"

namespace lps {
namespace {

TEST(ShardSpec, ParsesKOfNCountingFromZero) {
  auto s = parseShard("3/4");
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->index, 3);
  EXPECT_EQ(s->count, 4);
  EXPECT_EQ(s->text(), "3/4");
  auto whole = parseShard("0/1");
  ASSERT_TRUE(whole);
  EXPECT_TRUE(whole->isWhole());
}

TEST(ShardSpec, RejectsWhatIsNotKOfN) {
  for (const char* bad : {"", "1", "/", "4/4", "5/4", "-1/2", "1/0", "0/0", "a/b", " 1/2", "1/2 ",
                          "1/2/3", "1.0/2", "99999999999/2"}) {
    auto s = parseShard(bad);
    ASSERT_FALSE(s) << "'" << bad << "' was accepted";
    EXPECT_NE(s.message().find("K/N"), std::string::npos) << s.message();
  }
}

TEST(ShardSpec, RoundRobinByHand) {
  EXPECT_EQ(shardPositions(10, ShardSpec{1, 3}), (std::vector<std::size_t>{1, 4, 7}));
  EXPECT_EQ(shardPositions(10, ShardSpec{0, 3}), (std::vector<std::size_t>{0, 3, 6, 9}));
  EXPECT_EQ(shardPositions(2, ShardSpec{4, 5}), (std::vector<std::size_t>{}));
  EXPECT_EQ(shardPositions(3, ShardSpec{0, 1}), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(ShardSpec, EveryScanInExactlyOneShardForManyKAndN) {
  for (std::size_t total = 0; total <= 50; ++total) {
    for (int n = 1; n <= 13; ++n) {
      std::vector<int> times_seen(total, 0);
      std::size_t smallest = total + 1, largest = 0;
      for (int k = 0; k < n; ++k) {
        const ShardSpec shard{k, n};
        const std::vector<std::size_t> positions = shardPositions(total, shard);
        smallest = std::min(smallest, positions.size());
        largest = std::max(largest, positions.size());
        for (std::size_t j = 0; j < positions.size(); ++j) {
          ASSERT_LT(positions[j], total);
          if (j > 0) {
            ASSERT_LT(positions[j - 1], positions[j]) << "not ascending";
          }
          ASSERT_TRUE(shard.owns(positions[j]));
          ++times_seen[positions[j]];
        }
        // owns() and the list agree on every position, not only the listed ones.
        std::size_t owned = 0;
        for (std::size_t i = 0; i < total; ++i) owned += shard.owns(i);
        ASSERT_EQ(owned, positions.size());
      }
      for (std::size_t i = 0; i < total; ++i) {
        ASSERT_EQ(times_seen[i], 1) << "scan " << i << " of " << total << ", N = " << n;
      }
      EXPECT_LE(largest - smallest, 1u) << "uneven split of " << total << " over " << n;
    }
  }
}

}  // namespace
}  // namespace lps

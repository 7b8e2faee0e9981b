#pragma once
// Which part of a batch job one process does: shard K of N (K counts from 0, as Slurm's
// SLURM_ARRAY_TASK_ID does for --array=0-(N-1)). The sorted scan list is dealt round-robin:
// shard K gets the scans at positions K, K+N, K+2N, ... Round-robin keeps every shard's share of
// each sequence (and so its cost) even, and the split depends only on the list and on N.

#include <cstddef>
#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps {

struct ShardSpec {
  int index = 0;  // K, 0 <= K < N
  int count = 1;  // N

  bool isWhole() const { return count == 1; }
  bool owns(std::size_t position) const {
    return position % static_cast<std::size_t>(count) == static_cast<std::size_t>(index);
  }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// "K/N" with 0 <= K < N; anything else is an error that says what is expected.
Result<ShardSpec> parseShard(const std::string& text);

// Positions (ascending) of the scans shard `shard` does out of `total`.
std::vector<std::size_t> shardPositions(std::size_t total, const ShardSpec& shard);

}  // namespace lps

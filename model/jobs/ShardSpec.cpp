#include "model/jobs/ShardSpec.h"

#include <cctype>

namespace lps {
namespace {

// A non-negative decimal integer that fits an int, or -1.
int parseCount(const std::string& digits) {
  if (digits.empty() || digits.size() > 9) return -1;
  int value = 0;
  for (char c : digits) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
    value = value * 10 + (c - '0');
  }
  return value;
}

}  // namespace

Result<ShardSpec> parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const Error expected =
      badInput("--shard '" + text + "': expected K/N with 0 <= K < N, e.g. 0/4 (K counts from 0)");
  if (slash == std::string::npos) return expected;
  const int k = parseCount(text.substr(0, slash));
  const int n = parseCount(text.substr(slash + 1));
  if (k < 0 || n < 1 || k >= n) return expected;
  return ShardSpec{k, n};
}

std::vector<std::size_t> shardPositions(std::size_t total, const ShardSpec& shard) {
  std::vector<std::size_t> positions;
  for (std::size_t i = static_cast<std::size_t>(shard.index); i < total;
       i += static_cast<std::size_t>(shard.count)) {
    positions.push_back(i);
  }
  return positions;
}

}  // namespace lps

#pragma once
// The shared mutation engine of the fuzz tests: from one valid file (a seed) it derives a
// deterministic list of damaged variants, the kinds of damage real files and hostile inputs
// show: truncation at every length (short files) or at many lengths, header numbers replaced
// by extremes (0, -1, 2^32, 2^64 - 1, NaN, garbage), binary length and count fields set to huge
// values, float NaN / Inf, bit flips, byte runs inserted, deleted and duplicated, lines deleted
// and duplicated. The same seed bytes and rng seed always give the same variants, so a failure
// found in CI reproduces anywhere.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace lps::fuzz {

struct MutationOptions {
  // Text formats (headers, CSV, YAML, JSON): also replace whitespace-separated tokens and
  // delete or duplicate lines.
  bool text = false;
  // Every truncation length for seeds up to this size; a spread of lengths above it.
  std::size_t truncate_every_length_below = 2048;
  // Binary numeric fields are overwritten at every aligned offset of this many leading bytes
  // (where headers, lengths and counts sit).
  std::size_t header_bytes = 64;
  // Random damage (bit flips, byte runs, specials at random offsets) per seed.
  std::size_t random_mutations = 600;
  // The most tokens and lines of a text seed that get replaced or deleted (spread evenly).
  std::size_t max_tokens = 120;
  // Format-specific substitutes for a text token, tried beside the generic extremes
  // (e.g. "binary_compressed" for a PCD DATA line).
  std::vector<std::string> tokens;
  uint64_t rng_seed = 0x5eed;
};

// Calls `visit(variant, what)` for every variant of `seed`; `what` says which damage it has
// (for failure reports). Returns the number of variants.
std::size_t forEachMutation(
    const std::string& seed, const MutationOptions& options,
    const std::function<void(const std::string& variant, const std::string& what)>& visit);

}  // namespace lps::fuzz

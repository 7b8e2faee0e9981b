#pragma once
// Deterministic random numbers for the simulator. The distributions are written out here (not
// std::uniform_*_distribution) so that one seed gives the same bytes with any standard library.

#include <cmath>
#include <cstdint>

namespace lps {

// SplitMix64 finaliser: spreads a seed (or a combination of seeds) over all 64 bits.
constexpr uint64_t mixSeed(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
constexpr uint64_t combineSeeds(uint64_t a, uint64_t b) { return mixSeed(a ^ mixSeed(b)); }

// xoshiro256** generator with the few draws the simulator needs.
class SimRandom {
 public:
  explicit SimRandom(uint64_t seed) {
    uint64_t s = seed;
    for (auto& word : state_) {
      s = mixSeed(s);
      word = s;
    }
  }

  uint64_t next() {
    const uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Integer in [lo, hi], both included.
  int integer(int lo, int hi) {
    const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    return lo + static_cast<int>(next() % span);
  }
  bool chance(double p) { return uniform() < p; }
  // Box-Muller; one value per call keeps the sequence simple to reason about.
  double normal(double mean = 0.0, double sigma = 1.0) {
    const double u1 = 1.0 - uniform();  // (0, 1], log stays finite
    const double u2 = uniform();
    return mean + sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t state_[4];
};

}  // namespace lps

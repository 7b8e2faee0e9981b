#include "model/simulation/StreetKindMix.h"

#include <utility>

#include "model/simulation/SimRandom.h"

namespace lps {

namespace {
constexpr double kResidentialShare = 0.67;
constexpr double kAvenueShare = 0.10;
}  // namespace

StreetKind streetKindAtQuantile(double u) {
  return u < kResidentialShare                  ? StreetKind::kResidential
         : u < kResidentialShare + kAvenueShare ? StreetKind::kAvenue
                                                : StreetKind::kCountryRoad;
}

double streetKindShare(StreetKind kind) {
  switch (kind) {
    case StreetKind::kResidential:
      return kResidentialShare;
    case StreetKind::kAvenue:
      return kAvenueShare;
    case StreetKind::kCountryRoad:
      return 1.0 - kResidentialShare - kAvenueShare;
    case StreetKind::kAny:
      break;
  }
  return 0.0;
}

std::vector<StreetKind> stratifiedStreetKinds(std::size_t count, uint64_t seed) {
  SimRandom rng(combineSeeds(seed, 0x5354524545544B49ull));  // "STREETKI"
  const double offset = rng.uniform();
  std::vector<StreetKind> kinds;
  kinds.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    kinds.push_back(
        streetKindAtQuantile((static_cast<double>(i) + offset) / static_cast<double>(count)));
  }
  // Fisher-Yates with the simulator's own generator: the same order with any standard library.
  for (std::size_t i = count; i > 1; --i) {
    const auto j = static_cast<std::size_t>(rng.integer(0, static_cast<int>(i) - 1));
    std::swap(kinds[i - 1], kinds[j]);
  }
  return kinds;
}

}  // namespace lps

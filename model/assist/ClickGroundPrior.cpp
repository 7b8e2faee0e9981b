#include "model/assist/ClickGroundPrior.h"

namespace lps {

ClickGroundPrior clickGroundPrior(const GroundSegmentation& ground) {
  const std::size_t n = ground.is_ground.size();
  const bool cleared = ground.upright_cleared.size() == n;
  ClickGroundPrior prior;
  prior.region.resize(n);
  prior.uncertain.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    prior.uncertain[i] = cleared && ground.upright_cleared[i];
    prior.region[i] = prior.uncertain[i] ? 2u : ground.is_ground[i];
  }
  return prior;
}

}  // namespace lps

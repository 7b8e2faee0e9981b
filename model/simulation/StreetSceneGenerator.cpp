#include "model/simulation/StreetSceneGenerator.h"

#include "model/simulation/street/StreetBuilder.h"

namespace lps {

SimulatedScene generateStreetScene(uint64_t seed, const StreetSceneOptions& options) {
  return street::StreetBuilder(seed, options).build();
}

}  // namespace lps

// nuScenes-lidarseg .bin files: one uint8 class index (0..31) per point.

#include "model/nuscenes/LidarsegFile.h"
#include "tests/fuzz/FuzzTarget.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) {
  const std::string path = writeScratchFile("lidarseg/fuzz_lidarseg.bin", bytes);
  const ParseOutcome any_count = outcomeOf(readLidarsegFile(path));
  (void)readLidarsegFile(path, 40);
  return any_count;
}

std::vector<Seed> seeds() {
  std::string bytes;
  for (int i = 0; i < 40; ++i) bytes.push_back(static_cast<char>(i % 32));
  return {{"classes40", bytes, {}}};
}

}  // namespace

LPS_FUZZ_TARGET(LidarsegBin, parse, seeds)

}  // namespace lps::fuzz

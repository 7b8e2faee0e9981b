// nuScenes panoptic .npz label files (a zip holding data.npy), as writePanopticNpz writes them.

#include "model/io/AtomicFile.h"
#include "model/nuscenes/PanopticNpz.h"
#include "tests/fuzz/FuzzTarget.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) {
  const std::string path = writeScratchFile("panoptic/fuzz_panoptic.npz", bytes);
  const ParseOutcome any_count = outcomeOf(readPanopticNpz(path));
  (void)readPanopticNpz(path, 30);
  return any_count;
}

std::vector<Seed> seeds() {
  PanopticLabels labels(30);
  for (uint32_t i = 0; i < 30; ++i) labels.values()[i] = PanopticLabels::compose(i % 17, i % 4);
  const std::string path = writeScratchFile("seed/seed_panoptic.npz", "");
  if (!writePanopticNpz(path, labels)) return {};
  auto bytes = readWholeFile(path);
  MutationOptions o;
  o.header_bytes = 96;
  return {{"labels30", bytes ? *bytes : "", o}};
}

}  // namespace

LPS_FUZZ_TARGET(PanopticNpz, parse, seeds)

}  // namespace lps::fuzz

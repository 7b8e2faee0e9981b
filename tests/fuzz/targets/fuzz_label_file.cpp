// SemanticKITTI .label files: one uint32 per point (written by writeLabelFile).

#include "model/io/LabelFile.h"
#include "tests/fuzz/FuzzTarget.h"
#include "tests/fuzz/SeedData.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) {
  const std::string path = writeScratchFile("labels/000000.label", bytes);
  const ParseOutcome any_count = outcomeOf(readLabelFile(path));
  (void)readLabelFile(path, 20);  // with the scan's point count as well
  return any_count;
}

std::vector<Seed> seeds() {
  const std::string path = writeScratchFile("seed/000000.label", "");
  if (!writeLabelFile(path, sampleLabels(20))) return {};
  auto bytes = readWholeFile(path);
  return {{"labels20", bytes ? *bytes : "", {}}};
}

}  // namespace

LPS_FUZZ_TARGET(LabelFile, parse, seeds)

}  // namespace lps::fuzz

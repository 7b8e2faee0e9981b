// The provenance sidecar beside a .label file (who labelled each point), as
// writeProvenanceFile writes it; read back for the labels it belongs to.

#include "model/annotation/ProvenanceFile.h"
#include "model/io/AtomicFile.h"
#include "tests/fuzz/FuzzTarget.h"
#include "tests/fuzz/SeedData.h"

namespace lps::fuzz {
namespace {

constexpr std::size_t kPoints = 20;

ParseOutcome parse(const std::string& bytes) {
  const std::string label_path = scratchFolder() + "/provenance/000000.label";
  writeScratchFile("provenance/" + provenancePathFor("000000.label"), bytes);
  return outcomeOf(readProvenanceFile(label_path, sampleLabels(kPoints)));
}

std::vector<Seed> seeds() {
  std::vector<Provenance> provenance(kPoints);
  for (std::size_t i = 0; i < kPoints; ++i) provenance[i] = static_cast<Provenance>(i % 4);
  const std::string label_path = writeScratchFile("seed/000000.label", "");
  if (!writeProvenanceFile(label_path, sampleLabels(kPoints), provenance)) return {};
  auto bytes = readWholeFile(provenancePathFor(label_path));
  return {{"provenance20", bytes ? *bytes : "", {}}};
}

}  // namespace

LPS_FUZZ_TARGET(ProvenanceSidecar, parse, seeds)

}  // namespace lps::fuzz

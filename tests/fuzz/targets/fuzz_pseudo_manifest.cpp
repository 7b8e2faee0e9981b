// The manifest.json of a pseudo-label set, opened with the set (one scan, its labels and
// candidate table beside it).

#include <filesystem>

#include "model/curation/PseudoLabelSet.h"
#include "tests/fuzz/FuzzTarget.h"
#include "tests/fuzz/SeedData.h"

namespace lps::fuzz {
namespace {

// The set's folder, with everything but the manifest written once.
std::string setRoot() {
  static const std::string root = [] {
    const std::string seq = "pseudo_set/sequences/00/";
    writeScratchFile(seq + "velodyne/000000.bin", bytesOf(ringPoints(20)));
    writeScratchFile(seq + "labels/000000.label", bytesOf(sampleLabels(20).values()));
    writeScratchFile(seq + "candidates.csv",
                     "scan,instance_id,class,raw_class,learning_class,score,points\n"
                     "000000,1,car,10,1,0.9,8\n");
    return scratchFolder() + "/pseudo_set";
  }();
  return root;
}

ParseOutcome parse(const std::string& bytes) {
  const std::string root = setRoot();
  writeScratchFile("pseudo_set/manifest.json", bytes);
  return outcomeOf(PseudoLabelSet::open(root));
}

std::vector<Seed> seeds() {
  MutationOptions o;
  o.text = true;
  o.tokens = {"{}", "[]", "null", "true", "\"p_limit\":", "-1", "1e300", "\"x\"", "{\"a\":1}"};
  const std::string manifest =
      R"({"generator": "lps pseudo generate", "model": "m.h5", "model_sha256": "abc", )"
      R"("p_limit": 50, "params": {"softmax_threshold": 0.25}, "source_dataset": "src"})";
  return {{"manifest", manifest, o}};
}

}  // namespace

LPS_FUZZ_TARGET(PseudoManifest, parse, seeds)

}  // namespace lps::fuzz

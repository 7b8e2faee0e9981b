// EfficientLPS weights files (HDF5: root attributes with the architecture JSON, schema and class
// names, then one dataset per parameter), loaded through the Predictor facade as the GUI and
// `lps predict` load them. Built into test_fuzz_network, where lps_inference exists.

#include "inference/Predictor.h"
#include "inference/WeightsFile.h"
#include "model/io/AtomicFile.h"
#include "model/io/ResourcePaths.h"
#include "tests/fuzz/FuzzTarget.h"
#include "tests/support/TinyArchitecture.h"

namespace lps::fuzz {
namespace {

const LabelSchema& schema() {
  static const LabelSchema loaded = [] {
    auto s = LabelSchema::load(defaultSchemaPath());
    return s ? *s : LabelSchema();
  }();
  return loaded;
}

ParseOutcome parse(const std::string& bytes) {
  const std::string path = writeScratchFile("model/fuzz.h5", bytes);
  return outcomeOf(inference::Predictor::load(path, schema()));
}

std::vector<Seed> seeds() {
  const std::string path = writeScratchFile("seed/tiny.h5", "");
  if (!inference::createRandomWeightsFile(test::tinyArchitecture(), schema(), 7, path)) return {};
  auto bytes = readWholeFile(path);
  MutationOptions o;
  o.truncate_every_length_below = 0;  // ~1 MB: a spread of lengths
  o.header_bytes = 96;                // the superblock and the root object header's start
  o.random_mutations = 300;
  return {{"tiny_random", bytes ? *bytes : "", o}};
}

}  // namespace

LPS_FUZZ_TARGET(WeightsFile, parse, seeds)

}  // namespace lps::fuzz

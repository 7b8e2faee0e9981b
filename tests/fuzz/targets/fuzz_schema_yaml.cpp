// Label schema YAML (resources/schemas/*.yaml, or a user's own): yaml-cpp, then the schema's
// own checks (ids, learning map, colours).

#include "model/io/AtomicFile.h"
#include "model/io/ResourcePaths.h"
#include "model/schema/LabelSchema.h"
#include "tests/fuzz/FuzzTarget.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) {
  return outcomeOf(LabelSchema::parse(bytes, "fuzz.yaml"));
}

std::vector<Seed> seeds() {
  MutationOptions o;
  o.text = true;
  o.max_tokens = 60;  // the real schemas have ~600 tokens: a spread of them
  o.random_mutations = 400;
  o.tokens = {"-", "[]", "{}", "&a", "*a", "!!binary", "~", "65536", "4294967296", "'", "|"};
  // A small schema whose every token is replaced (the real ones get a spread of theirs).
  MutationOptions every = o;
  every.max_tokens = 200;
  std::vector<Seed> out = {{"minimal",
                            "name: tiny\nthings: [1]\nlabels: {0: unlabeled, 10: car, 40: road}\n"
                            "color_map: {0: [0, 0, 0], 10: [245, 150, 100], 40: [255, 0, 255]}\n"
                            "learning_map: {0: 0, 10: 1, 40: 2}\n"
                            "learning_map_inv: {0: 0, 1: 10, 2: 40}\n"
                            "learning_ignore: {0: true, 1: false, 2: false}\n"
                            "content: {0: 0.1, 10: 0.5, 40: 0.4}\n"
                            "split: {train: [0, 1], valid: [8]}\n",
                            every}};
  for (const char* name : {"semantic-kitti.yaml", "nuscenes.yaml"}) {
    auto text = readWholeFile(resourcePath(std::string("schemas/") + name));
    if (text) out.push_back({name, *text, o});
  }
  return out;
}

}  // namespace

LPS_FUZZ_TARGET(SchemaYaml, parse, seeds)

}  // namespace lps::fuzz

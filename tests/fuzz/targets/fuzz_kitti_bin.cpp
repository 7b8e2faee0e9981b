// KITTI .bin scans: float32 x, y, z, remission records.

#include "model/io/PointCloudReaders.h"
#include "tests/fuzz/FuzzTarget.h"
#include "tests/fuzz/SeedData.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) { return outcomeOf(parseKittiBin(bytes, "fuzz.bin")); }

std::vector<Seed> seeds() {
  return {{"ring20", bytesOf(ringPoints(20)), {}}, {"one", bytesOf(ringPoints(1)), {}}};
}

}  // namespace

LPS_FUZZ_TARGET(KittiBin, parse, seeds)

}  // namespace lps::fuzz

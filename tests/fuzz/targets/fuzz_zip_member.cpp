// Zip archives read in memory through libzip (an .npz is one): central directory, local
// headers, deflate streams and CRCs.

#include "model/nuscenes/NpyArray.h"
#include "model/nuscenes/ZipArchive.h"
#include "tests/fuzz/FuzzTarget.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) {
  return outcomeOf(readZipMember(bytes, "data.npy", "fuzz.npz"));
}

std::vector<Seed> seeds() {
  std::vector<uint16_t> values(300);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<uint16_t>(i * 7);
  auto one = buildZipArchive({{"data.npy", encodeNpyUint16(values)}});
  auto two = buildZipArchive({{"notes.txt", "hello"}, {"data.npy", encodeNpyUint16({1, 2, 3})}});
  MutationOptions o;
  o.header_bytes = 96;  // the local header; the central directory sits at the end
  std::vector<Seed> out;
  if (one) out.push_back({"one_member", *one, o});
  if (two) out.push_back({"two_members", *two, o});
  return out;
}

}  // namespace

LPS_FUZZ_TARGET(ZipMember, parse, seeds)

}  // namespace lps::fuzz

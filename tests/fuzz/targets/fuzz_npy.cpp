// NumPy .npy arrays of integers (the payload of a panoptic .npz): magic, version, a header
// length, a Python-dict header ('descr', 'fortran_order', 'shape'), then the data.

#include <cstring>

#include "model/nuscenes/NpyArray.h"
#include "tests/fuzz/FuzzTarget.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) { return outcomeOf(decodeNpy(bytes, "fuzz.npy")); }

// A format `major`.0 file with `dict` as its header (padded with spaces to 64 bytes).
std::string npyFile(int major, std::string dict, const std::string& data) {
  const std::size_t length_bytes = major == 1 ? 2 : 4;
  const std::size_t prefix = 6 + 2 + length_bytes;
  while ((prefix + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  std::string out = "\x93NUMPY";
  out += static_cast<char>(major);
  out += '\0';
  const uint32_t length = static_cast<uint32_t>(dict.size());
  out.append(reinterpret_cast<const char*>(&length), length_bytes);
  return out + dict + data;
}

MutationOptions npyOptions() {
  MutationOptions o;
  o.text = true;  // the header dict is text
  o.tokens = {"'<u2',", "'>i8',", "'<f4',", "'|b1',", "True,",
              "(4,",    "(2,",    "3),",    "(),",    "(99999999999999999999,),",
              "(-1,),"};
  return o;
}

std::vector<Seed> seeds() {
  const std::vector<uint16_t> values = {0, 1000, 17001, 65535, 9, 9};
  const std::string u2(reinterpret_cast<const char*>(values.data()), values.size() * 2);
  std::string be_i8;
  for (int64_t v : {int64_t{-5}, int64_t{7}, int64_t{1} << 40}) {
    for (int b = 7; b >= 0; --b)
      be_i8 += static_cast<char>((static_cast<uint64_t>(v) >> (8 * b)) & 0xFF);
  }
  return {
      {"encoded_u2", encodeNpyUint16(values), npyOptions()},
      {"v2_be_i8_2d",
       npyFile(2, "{'descr': '>i8', 'fortran_order': False, 'shape': (3, 1), }", be_i8),
       npyOptions()},
      {"v3_u1",
       npyFile(3, "{'descr': '|u1', 'fortran_order': False, 'shape': (4,), }", "\x01\x02\x03\x04"),
       npyOptions()},
  };
}

}  // namespace

LPS_FUZZ_TARGET(Npy, parse, seeds)

}  // namespace lps::fuzz

// PCD files: a text header (FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, POINTS, DATA), then ascii
// or binary data; binary_compressed must be refused with a message.

#include <cstring>

#include "model/io/PointCloudReaders.h"
#include "tests/fuzz/FuzzTarget.h"
#include "tests/fuzz/SeedData.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) { return outcomeOf(parsePcd(bytes, "fuzz.pcd")); }

// Header tokens a damaged or hostile PCD may hold instead of the right one.
MutationOptions pcdOptions() {
  MutationOptions o;
  o.text = true;
  o.tokens = {"16",     "3",    "-4",       "F",      "U",
              "I",      "Q",    "ascii",    "binary", "binary_compressed",
              "FIELDS", "SIZE", "TYPE",     "COUNT",  "POINTS",
              "DATA",   "rgb",  "intensity"};
  return o;
}

std::vector<Seed> seeds() {
  const MutationOptions text = pcdOptions();
  std::vector<Seed> out;
  std::string ascii =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\n"
      "COUNT 1 1 1 1\nWIDTH 6\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 6\nDATA ascii\n";
  for (const LidarPoint& p : ringPoints(6)) {
    ascii += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + " " +
             std::to_string(p.intensity) + "\n";
  }
  out.push_back({"ascii", ascii, text});
  // Binary: double x y z, a packed rgb float, an int16 ring with COUNT 2.
  std::string binary =
      "VERSION 0.7\nFIELDS x y z rgb ring\nSIZE 8 8 8 4 2\nTYPE F F F F I\nCOUNT 1 1 1 1 2\n"
      "WIDTH 4\nHEIGHT 1\nPOINTS 4\nDATA binary\n";
  for (const LidarPoint& p : ringPoints(4)) {
    const double xyz[3] = {p.x, p.y, p.z};
    const uint32_t rgb_bits = 0x00804020u;
    float rgb;
    std::memcpy(&rgb, &rgb_bits, 4);
    const int16_t ring[2] = {3, -7};
    binary.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
    binary.append(reinterpret_cast<const char*>(&rgb), sizeof rgb);
    binary.append(reinterpret_cast<const char*>(ring), sizeof ring);
  }
  out.push_back({"binary", binary, text});
  // Unsigned 1- and 4-byte fields, no COUNT line, POINTS from WIDTH x HEIGHT.
  std::string small =
      "FIELDS x y z intensity\nSIZE 4 4 4 1\nTYPE U U I U\nWIDTH 2\nHEIGHT 2\nDATA binary\n";
  for (uint32_t i = 0; i < 4; ++i) {
    const uint32_t x = i, y = 2 * i;
    const int32_t z = -static_cast<int32_t>(i);
    const uint8_t intensity = static_cast<uint8_t>(60 * i);
    small.append(reinterpret_cast<const char*>(&x), 4);
    small.append(reinterpret_cast<const char*>(&y), 4);
    small.append(reinterpret_cast<const char*>(&z), 4);
    small.append(reinterpret_cast<const char*>(&intensity), 1);
  }
  out.push_back({"unsigned", small, text});
  return out;
}

}  // namespace

LPS_FUZZ_TARGET(Pcd, parse, seeds)

}  // namespace lps::fuzz

#pragma once
// Writing small test scans to disk.

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "model/core/Scan.h"

namespace lps::test {

inline void writeRawFile(const std::string& path, const void* data, std::size_t bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
}

inline std::string readWholeFileForTest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void writeKittiBin(const std::string& path, const std::vector<LidarPoint>& points) {
  writeRawFile(path, points.data(), points.size() * sizeof(LidarPoint));
}

}  // namespace lps::test

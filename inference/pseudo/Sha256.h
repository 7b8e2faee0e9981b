#pragma once
// SHA-256 (FIPS 180-4) of bytes or of a file, as lowercase hex: the pseudo-label manifest names
// the exact model file that made the labels.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/core/Result.h"

namespace lps::inference {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t bytes);
  // Finishes the digest; the object must not be updated afterwards.
  std::string hexDigest();

 private:
  void compress(const uint8_t* block);
  std::array<uint32_t, 8> state_;
  std::array<uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  uint64_t total_bytes_ = 0;
};

std::string sha256Hex(const std::string& bytes);
// Streams the file; fails with a message naming it when it cannot be read.
Result<std::string> sha256OfFile(const std::string& path);

}  // namespace lps::inference

#pragma once
// Building and parsing the binary files LPS Studio writes itself (autosave journal, provenance
// sidecar): plain values in the machine's byte order (little-endian on the x86-64 and ARM64
// machines it runs on), with bounds-checked reads.

#include <cstddef>
#include <cstring>
#include <string>

namespace lps {

class ByteWriter {
 public:
  template <class T>
  void put(T value) {
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void putBytes(const std::string& s) { bytes_.insert(bytes_.end(), s.begin(), s.end()); }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  ByteReader(const char* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  bool get(T& value) {
    if (size_ - pos_ < sizeof(T)) return false;
    std::memcpy(&value, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  bool getBytes(std::size_t n, std::string& out) {
    if (size_ - pos_ < n) return false;
    out.assign(data_ + pos_, n);
    pos_ += n;
    return true;
  }
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return size_ - pos_; }

 private:
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace lps

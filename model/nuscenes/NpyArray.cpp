#include "model/nuscenes/NpyArray.h"

#include <cctype>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

namespace lps {
namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicSize = 6;
constexpr std::size_t kAlignment = 64;  // numpy pads headers so the data starts 64-aligned

// One value of the header's Python dict literal: a string, a bool or a tuple of integers.
struct HeaderValue {
  enum Kind { kString, kBool, kTuple } kind = kString;
  std::string text;
  bool flag = false;
  std::vector<std::size_t> tuple;
};

// Parses the dict literal numpy writes ({'descr': '<u2', 'fortran_order': False, 'shape': (3,), }).
class HeaderParser {
 public:
  explicit HeaderParser(const std::string& text) : s_(text) {}

  std::optional<std::map<std::string, HeaderValue>> parseDict(std::string& why) {
    std::map<std::string, HeaderValue> dict;
    skipSpace();
    if (!take('{')) return fail(why, "expected '{'");
    while (true) {
      skipSpace();
      if (take('}')) return dict;
      std::string key;
      if (!parseString(key)) return fail(why, "expected a quoted key");
      skipSpace();
      if (!take(':')) return fail(why, "expected ':' after '" + key + "'");
      skipSpace();
      HeaderValue value;
      if (!parseValue(value, why)) return std::nullopt;
      dict[key] = value;
      skipSpace();
      if (take(',')) continue;
      skipSpace();
      if (take('}')) return dict;
      return fail(why, "expected ',' or '}' after '" + key + "'");
    }
  }

 private:
  static std::nullopt_t fail(std::string& why, const std::string& what) {
    why = what;
    return std::nullopt;
  }
  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool take(char c) {
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool parseString(std::string& out) {
    if (pos_ >= s_.size() || (s_[pos_] != '\'' && s_[pos_] != '"')) return false;
    const char quote = s_[pos_++];
    const std::size_t end = s_.find(quote, pos_);
    if (end == std::string::npos) return false;
    out = s_.substr(pos_, end - pos_);
    pos_ = end + 1;
    return true;
  }
  bool parseWord(const char* word) {
    const std::size_t n = std::strlen(word);
    if (s_.compare(pos_, n, word) != 0) return false;
    pos_ += n;
    return true;
  }
  bool parseValue(HeaderValue& v, std::string& why) {
    if (parseString(v.text)) {
      v.kind = HeaderValue::kString;
      return true;
    }
    if (parseWord("True")) {
      v.kind = HeaderValue::kBool;
      v.flag = true;
      return true;
    }
    if (parseWord("False")) {
      v.kind = HeaderValue::kBool;
      v.flag = false;
      return true;
    }
    if (take('(')) {
      v.kind = HeaderValue::kTuple;
      while (true) {
        skipSpace();
        if (take(')')) return true;
        std::size_t digits = 0, n = 0;
        while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
          if (n > std::numeric_limits<std::size_t>::max() / 10 - 10) {
            why = "shape dimension too large";
            return false;
          }
          n = n * 10 + static_cast<std::size_t>(s_[pos_++] - '0');
          ++digits;
        }
        if (digits == 0) {
          why = "shape holds something other than non-negative integers";
          return false;
        }
        v.tuple.push_back(n);
        skipSpace();
        if (take(',')) continue;
        skipSpace();
        if (take(')')) return true;
        why = "expected ',' or ')' in shape";
        return false;
      }
    }
    why = "unsupported value at header offset " + std::to_string(pos_) +
          " (structured dtypes are not supported)";
    return false;
  }

  const std::string& s_;
  std::size_t pos_ = 0;
};

struct IntegerType {
  bool is_signed = false;
  std::size_t size = 0;
  bool big_endian = false;
};

std::optional<IntegerType> integerTypeOf(const std::string& descr) {
  if (descr.size() < 3) return std::nullopt;
  IntegerType t;
  const char order = descr[0];
  if (order != '<' && order != '>' && order != '|' && order != '=') return std::nullopt;
  t.big_endian = order == '>';
  if (descr[1] != 'u' && descr[1] != 'i') return std::nullopt;
  t.is_signed = descr[1] == 'i';
  const std::string size = descr.substr(2);
  if (size != "1" && size != "2" && size != "4" && size != "8") return std::nullopt;
  t.size = static_cast<std::size_t>(size[0] - '0');
  if (order == '|' && t.size != 1) return std::nullopt;
  return t;
}

// One element of the payload, sign-extended as its dtype says.
bool readElement(const unsigned char* p, const IntegerType& t, int64_t& out) {
  uint64_t u = 0;
  for (std::size_t b = 0; b < t.size; ++b) {
    const std::size_t byte = t.big_endian ? t.size - 1 - b : b;
    u |= static_cast<uint64_t>(p[byte]) << (8 * b);
  }
  if (t.is_signed) {
    const unsigned bits = static_cast<unsigned>(8 * t.size);
    if (bits < 64 && (u >> (bits - 1)) & 1u) u |= ~uint64_t{0} << bits;
    out = static_cast<int64_t>(u);
    return true;
  }
  if (u > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) return false;
  out = static_cast<int64_t>(u);
  return true;
}

Error npyError(const std::string& origin, const std::string& what) {
  return badInput(origin + ": not a readable .npy array: " + what);
}

}  // namespace

Result<NpyIntArray> decodeNpy(const std::string& bytes, const std::string& origin) {
  if (bytes.size() < kMagicSize + 4 || bytes.compare(0, kMagicSize, kMagic, kMagicSize) != 0) {
    return npyError(origin, "missing the \\x93NUMPY magic");
  }
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  const int major = u[6];
  std::size_t header_len = 0, header_start = 0;
  if (major == 1) {
    header_len = u[8] | (static_cast<std::size_t>(u[9]) << 8);
    header_start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) return npyError(origin, "truncated header length");
    header_len = u[8] | (static_cast<std::size_t>(u[9]) << 8) |
                 (static_cast<std::size_t>(u[10]) << 16) | (static_cast<std::size_t>(u[11]) << 24);
    header_start = 12;
  } else {
    return npyError(origin, "format version " + std::to_string(major) + "." + std::to_string(u[7]) +
                                " is unknown (expected 1.0, 2.0 or 3.0)");
  }
  if (header_start + header_len > bytes.size()) {
    return npyError(origin, "header of " + std::to_string(header_len) + " bytes runs past the " +
                                std::to_string(bytes.size()) + "-byte file");
  }
  const std::string header = bytes.substr(header_start, header_len);
  std::string why;
  auto dict = HeaderParser(header).parseDict(why);
  if (!dict) return npyError(origin, "header " + why);
  for (const char* key : {"descr", "fortran_order", "shape"}) {
    if (!dict->count(key)) return npyError(origin, std::string("header lacks '") + key + "'");
  }
  const HeaderValue& descr = dict->at("descr");
  const HeaderValue& fortran = dict->at("fortran_order");
  const HeaderValue& shape = dict->at("shape");
  if (descr.kind != HeaderValue::kString) return npyError(origin, "'descr' is not a string");
  if (fortran.kind != HeaderValue::kBool) return npyError(origin, "'fortran_order' is not a bool");
  if (shape.kind != HeaderValue::kTuple) return npyError(origin, "'shape' is not a tuple");
  const auto type = integerTypeOf(descr.text);
  if (!type) {
    return npyError(origin, "dtype '" + descr.text +
                                "' is not an integer type (expected e.g. '<u2', '<u4', '<i4')");
  }
  std::size_t count = 1, non_unit_dims = 0;
  for (std::size_t d : shape.tuple) {
    if (d != 0 && count > std::numeric_limits<std::size_t>::max() / d) {
      return npyError(origin, "shape too large");
    }
    count *= d;
    non_unit_dims += d > 1 ? 1 : 0;
  }
  // Column-major order only changes the element order when two dimensions exceed 1.
  if (fortran.flag && non_unit_dims > 1) {
    return npyError(origin,
                    "fortran_order arrays with more than one non-trivial axis are not "
                    "supported");
  }
  const std::size_t data_start = header_start + header_len;
  const std::size_t expected = count * type->size;
  if (bytes.size() - data_start != expected) {
    return npyError(origin, "shape and dtype '" + descr.text + "' need " +
                                std::to_string(expected) + " data bytes but the file holds " +
                                std::to_string(bytes.size() - data_start));
  }
  NpyIntArray array;
  array.descr = descr.text;
  array.shape = shape.tuple;
  array.values.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (!readElement(u + data_start + i * type->size, *type, array.values[i])) {
      return npyError(origin, "element " + std::to_string(i) + " exceeds the int64 range");
    }
  }
  return array;
}

std::string encodeNpyUint16(const std::vector<uint16_t>& values) {
  std::string header = "{'descr': '<u2', 'fortran_order': False, 'shape': (" +
                       std::to_string(values.size()) + ",), }";
  // Pad with spaces and end with a newline so the payload starts on a 64-byte boundary.
  const std::size_t preamble = kMagicSize + 2 + 2;
  const std::size_t unpadded = preamble + header.size() + 1;
  header.append((kAlignment - unpadded % kAlignment) % kAlignment, ' ');
  header.push_back('\n');
  std::string out(kMagic, kMagicSize);
  out.push_back('\x01');
  out.push_back('\x00');
  out.push_back(static_cast<char>(header.size() & 0xFF));
  out.push_back(static_cast<char>((header.size() >> 8) & 0xFF));
  out += header;
  out.reserve(out.size() + 2 * values.size());
  for (uint16_t v : values) {
    out.push_back(static_cast<char>(v & 0xFF));
    out.push_back(static_cast<char>(v >> 8));
  }
  return out;
}

}  // namespace lps

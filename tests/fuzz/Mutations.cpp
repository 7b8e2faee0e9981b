#include "tests/fuzz/Mutations.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <limits>
#include <random>

namespace lps::fuzz {
namespace {

// Extremes a number in a text header may be replaced by.
const char* const kTextExtremes[] = {"0",
                                     "-1",
                                     "1",
                                     "255",
                                     "65536",
                                     "4294967295",
                                     "4294967296",
                                     "9223372036854775807",
                                     "18446744073709551615",
                                     "99999999999999999999999",
                                     "-9223372036854775808",
                                     "1e308",
                                     "-1e308",
                                     "1e-320",
                                     "nan",
                                     "inf",
                                     "-inf",
                                     "0x10",
                                     "1.5",
                                     "x",
                                     "",
                                     "\"",
                                     "[",
                                     "{",
                                     ":",
                                     ","};

// 32-bit values a binary length, count or offset field may be replaced by.
const uint32_t kU32Extremes[] = {0u, 1u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu, 0x00010000u};
const uint64_t kU64Extremes[] = {0ull, 0xFFFFFFFFFFFFFFFFull, 0x7FFFFFFFFFFFFFFFull, 1ull << 40};

template <class T>
std::string withValueAt(const std::string& seed, std::size_t offset, T value) {
  std::string out = seed;
  std::memcpy(&out[offset], &value, sizeof(T));
  return out;
}

// [begin, end) of each whitespace-separated token.
std::vector<std::pair<std::size_t, std::size_t>> tokensOf(const std::string& text) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const std::size_t begin = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i > begin) out.emplace_back(begin, i);
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> linesOf(const std::string& text) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    end = end == std::string::npos ? text.size() : end + 1;
    out.emplace_back(begin, end);
    begin = end;
  }
  return out;
}

// At most `limit` indices spread evenly over [0, n).
std::vector<std::size_t> spread(std::size_t n, std::size_t limit) {
  std::vector<std::size_t> out;
  if (n == 0) return out;
  const std::size_t count = std::min(n, limit);
  for (std::size_t k = 0; k < count; ++k) out.push_back(k * n / count);
  return out;
}

class Visitor {
 public:
  explicit Visitor(const std::function<void(const std::string&, const std::string&)>& visit)
      : visit_(visit) {}
  void operator()(const std::string& variant, const std::string& what) {
    visit_(variant, what);
    ++count_;
  }
  std::size_t count() const { return count_; }

 private:
  const std::function<void(const std::string&, const std::string&)>& visit_;
  std::size_t count_ = 0;
};

void truncations(const std::string& seed, const MutationOptions& o, Visitor& visit) {
  std::vector<std::size_t> lengths;
  if (seed.size() <= o.truncate_every_length_below) {
    for (std::size_t n = 0; n < seed.size(); ++n) lengths.push_back(n);
  } else {
    for (std::size_t n = 0; n < 256; ++n) lengths.push_back(n);
    for (std::size_t n : spread(seed.size(), 256)) lengths.push_back(n);
    for (std::size_t back = 1; back <= 16; ++back) lengths.push_back(seed.size() - back);
  }
  for (std::size_t n : lengths) visit(seed.substr(0, n), "truncated to " + std::to_string(n));
}

void textDamage(const std::string& seed, const MutationOptions& o, Visitor& visit) {
  const auto tokens = tokensOf(seed);
  std::vector<std::string> substitutes(std::begin(kTextExtremes), std::end(kTextExtremes));
  substitutes.insert(substitutes.end(), o.tokens.begin(), o.tokens.end());
  for (std::size_t t : spread(tokens.size(), o.max_tokens)) {
    const auto [begin, end] = tokens[t];
    for (const std::string& s : substitutes) {
      visit(seed.substr(0, begin) + s + seed.substr(end), "token " + std::to_string(t) + " '" +
                                                              seed.substr(begin, end - begin) +
                                                              "' -> '" + s + "'");
    }
  }
  const auto lines = linesOf(seed);
  for (std::size_t l : spread(lines.size(), o.max_tokens)) {
    const auto [begin, end] = lines[l];
    visit(seed.substr(0, begin) + seed.substr(end), "line " + std::to_string(l) + " deleted");
    visit(seed.substr(0, end) + seed.substr(begin), "line " + std::to_string(l) + " duplicated");
  }
}

void binaryFields(const std::string& seed, const MutationOptions& o, Visitor& visit) {
  const std::size_t span = std::min(seed.size(), o.header_bytes);
  for (std::size_t at = 0; at + 4 <= span; at += 4) {
    for (uint32_t v : kU32Extremes) {
      visit(withValueAt(seed, at, v), "u32 at " + std::to_string(at) + " = " + std::to_string(v));
    }
  }
  for (std::size_t at = 0; at + 8 <= span; at += 8) {
    for (uint64_t v : kU64Extremes) {
      visit(withValueAt(seed, at, v), "u64 at " + std::to_string(at) + " = " + std::to_string(v));
    }
  }
  // Unaligned 16-bit lengths (npy headers, zip records) and single bytes.
  for (std::size_t at = 0; at + 2 <= span; ++at) {
    visit(withValueAt(seed, at, uint16_t{0xFFFF}), "u16 at " + std::to_string(at) + " = 65535");
    visit(withValueAt(seed, at, uint8_t{0}), "byte at " + std::to_string(at) + " = 0");
  }
}

// FNV-1a: the same on every platform (std::hash is not), so the variants are too.
uint64_t fnv1a(const std::string& bytes) {
  uint64_t h = 14695981039346656037ull;
  for (char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

void randomDamage(const std::string& seed, const MutationOptions& o, Visitor& visit) {
  std::mt19937_64 rng(o.rng_seed ^ fnv1a(seed));
  auto below = [&rng](std::size_t n) {
    return n == 0 ? std::size_t{0} : static_cast<std::size_t>(rng() % n);
  };
  const float specials[] = {std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            3.4e38f,
                            -0.0f,
                            1e-45f};
  for (std::size_t m = 0; m < o.random_mutations; ++m) {
    std::string out = seed;
    std::string what;
    switch (m % 6) {
      case 0: {  // 1-8 bit flips
        const std::size_t flips = 1 + below(8);
        for (std::size_t k = 0; k < flips && !out.empty(); ++k) {
          out[below(out.size())] ^= static_cast<char>(1u << below(8));
        }
        what = std::to_string(flips) + " bit flips";
        break;
      }
      case 1: {  // a float special at a 4-byte aligned offset
        if (out.size() < 4) continue;
        const std::size_t at = 4 * below(out.size() / 4);
        const float f = specials[below(std::size(specials))];
        std::memcpy(&out[at], &f, 4);
        what = "float special at " + std::to_string(at);
        break;
      }
      case 2: {  // random bytes inserted
        const std::size_t at = below(out.size() + 1), n = 1 + below(64);
        std::string run(n, '\0');
        for (char& c : run) c = static_cast<char>(rng());
        out.insert(at, run);
        what = std::to_string(n) + " random bytes inserted at " + std::to_string(at);
        break;
      }
      case 3: {  // a run deleted
        if (out.empty()) continue;
        const std::size_t at = below(out.size()),
                          n = 1 + below(std::min<std::size_t>(64, out.size() - at));
        out.erase(at, n);
        what = std::to_string(n) + " bytes deleted at " + std::to_string(at);
        break;
      }
      case 4: {  // a run duplicated
        if (out.empty()) continue;
        const std::size_t at = below(out.size()),
                          n = 1 + below(std::min<std::size_t>(256, out.size() - at));
        out.insert(at, out.substr(at, n));
        what = std::to_string(n) + " bytes duplicated at " + std::to_string(at);
        break;
      }
      default: {  // a byte run overwritten by random values
        if (out.empty()) continue;
        const std::size_t at = below(out.size()),
                          n = 1 + below(std::min<std::size_t>(16, out.size() - at));
        for (std::size_t k = 0; k < n; ++k) out[at + k] = static_cast<char>(rng());
        what = std::to_string(n) + " random bytes written at " + std::to_string(at);
        break;
      }
    }
    visit(out, "random #" + std::to_string(m) + ": " + what);
  }
}

}  // namespace

std::size_t forEachMutation(
    const std::string& seed, const MutationOptions& options,
    const std::function<void(const std::string& variant, const std::string& what)>& visit) {
  Visitor visitor(visit);
  visitor(seed, "the seed itself");
  truncations(seed, options, visitor);
  if (options.text) textDamage(seed, options, visitor);
  binaryFields(seed, options, visitor);
  randomDamage(seed, options, visitor);
  visitor(seed + seed, "the seed twice");
  visitor(seed + std::string(1, '\0'), "a NUL appended");
  return visitor.count();
}

}  // namespace lps::fuzz

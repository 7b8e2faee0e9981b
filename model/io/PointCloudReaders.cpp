#include "model/io/PointCloudReaders.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

#include "model/io/AtomicFile.h"

namespace lps {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Status checkNonEmpty(const std::string& origin, const std::string& bytes) {
  if (bytes.empty()) return badInput(origin + ": file is empty (0 points)");
  return Status::ok();
}

Error sizeError(const std::string& path, std::size_t size, std::size_t record) {
  std::ostringstream m;
  m << path << ": size " << size << " bytes is not a multiple of " << record
    << " bytes per point; the file is truncated or not this format (" << size % record
    << " trailing bytes at offset " << size - size % record << ")";
  return badInput(m.str());
}

// A PCD field is at most this many elements (a point is read into memory whole).
constexpr long kMaxPcdCount = 1 << 16;

struct PcdHeader {
  std::vector<std::string> fields;
  std::vector<int> sizes;
  std::vector<char> types;
  std::vector<int> counts;
  std::size_t points = 0;
  std::string data;
  std::size_t data_offset = 0;

  int fieldIndex(const std::string& name) const {
    auto it = std::find(fields.begin(), fields.end(), name);
    return it == fields.end() ? -1 : static_cast<int>(it - fields.begin());
  }
};

// The rest of a header line as whole numbers in [lo, hi]; an error names the line and the token.
template <class T>
Status readNumbers(const std::string& origin, const std::string& key, std::istringstream& line,
                   long long lo, unsigned long long hi, std::vector<T>& out) {
  for (std::string token; line >> token;) {
    const char* begin = token.c_str();
    char* end = nullptr;
    errno = 0;
    const bool negative = token[0] == '-';
    const long long sv = negative ? std::strtoll(begin, &end, 10) : 0;
    const unsigned long long uv = negative ? 0 : std::strtoull(begin, &end, 10);
    if (end != begin + token.size() || errno == ERANGE || (negative && sv < lo) ||
        (!negative && uv > hi)) {
      return badInput(origin + ": PCD header " + key + " has '" + token +
                      "', expected a whole number from " + std::to_string(lo) + " to " +
                      std::to_string(hi));
    }
    out.push_back(negative ? static_cast<T>(sv) : static_cast<T>(uv));
  }
  return Status::ok();
}

// One number for WIDTH, HEIGHT or POINTS.
Status readCount(const std::string& origin, const std::string& key, std::istringstream& line,
                 std::size_t& out) {
  std::vector<std::size_t> v;
  if (Status s = readNumbers(origin, key, line, 0, std::numeric_limits<std::size_t>::max(), v); !s)
    return s;
  if (v.size() != 1) return badInput(origin + ": PCD header " + key + " needs one number");
  out = v[0];
  return Status::ok();
}

Status checkPcdFields(const std::string& origin, const PcdHeader& h) {
  for (std::size_t f = 0; f < h.fields.size(); ++f) {
    const std::string where = origin + ": PCD field '" + h.fields[f] + "' ";
    const char t = h.types[f];
    const int size = h.sizes[f];
    if (t != 'F' && t != 'U' && t != 'I') {
      return badInput(where + "has TYPE " + std::string(1, t) + ", expected F, U or I");
    }
    if (t == 'F' ? size != 4 && size != 8 : size != 1 && size != 2 && size != 4 && size != 8) {
      return badInput(where + "has SIZE " + std::to_string(size) + " for TYPE " +
                      std::string(1, t) + ", expected " + (t == 'F' ? "4 or 8" : "1, 2, 4 or 8"));
    }
    if (h.counts[f] < 1) {
      return badInput(where + "has COUNT " + std::to_string(h.counts[f]) + ", expected 1 or more");
    }
  }
  return Status::ok();
}

Result<PcdHeader> parsePcdHeader(const std::string& path, const std::string& bytes) {
  PcdHeader h;
  std::size_t pos = 0;
  std::size_t width = 0, height = 1;
  bool have_points = false;
  while (pos < bytes.size()) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) break;
    std::istringstream line(bytes.substr(pos, eol - pos));
    pos = eol + 1;
    std::string key;
    line >> key;
    if (key.empty() || key[0] == '#') continue;
    Status read;
    if (key == "FIELDS") {
      for (std::string f; line >> f;) h.fields.push_back(f);
    } else if (key == "SIZE") {
      read = readNumbers(path, key, line, 0, 8, h.sizes);
    } else if (key == "TYPE") {
      for (std::string v; line >> v;) h.types.push_back(v.size() == 1 ? v[0] : '?');
    } else if (key == "COUNT") {
      read = readNumbers(path, key, line, 0, kMaxPcdCount, h.counts);
    } else if (key == "WIDTH") {
      read = readCount(path, key, line, width);
    } else if (key == "HEIGHT") {
      read = readCount(path, key, line, height);
    } else if (key == "POINTS") {
      read = readCount(path, key, line, h.points);
      have_points = true;
    } else if (key == "DATA") {
      line >> h.data;
      h.data_offset = pos;
      break;
    }
    if (!read) return read.error();
  }
  if (h.data.empty()) return badInput(path + ": PCD header has no DATA line");
  if (!have_points) {
    if (height != 0 && width > std::numeric_limits<std::size_t>::max() / height) {
      return badInput(path + ": PCD header WIDTH x HEIGHT is too large");
    }
    h.points = width * height;
  }
  if (h.counts.empty()) h.counts.assign(h.fields.size(), 1);
  if (h.sizes.size() != h.fields.size() || h.types.size() != h.fields.size() ||
      h.counts.size() != h.fields.size()) {
    return badInput(path + ": PCD header FIELDS/SIZE/TYPE/COUNT lengths differ");
  }
  if (Status fields = checkPcdFields(path, h); !fields) return fields.error();
  for (const char* f : {"x", "y", "z"}) {
    if (h.fieldIndex(f) < 0) return badInput(path + ": PCD has no field '" + f + "'");
  }
  if (h.data != "ascii" && h.data != "binary") {
    return badInput(path + ": PCD DATA " + h.data + " is not supported (use ascii or binary)");
  }
  if (h.points == 0) return badInput(path + ": PCD header says 0 points");
  return h;
}

// Reads one scalar of a PCD field as double, whatever its stored type (checkPcdFields has
// limited `size` to 1, 2, 4 or 8 bytes).
double readScalar(const char* p, char type, int size) {
  if (type == 'F' && size == 4) {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  if (type == 'F' && size == 8) {
    double v;
    std::memcpy(&v, p, 8);
    return v;
  }
  if (type == 'U') {
    uint64_t v = 0;
    std::memcpy(&v, p, size);
    return static_cast<double>(v);
  }
  uint64_t bits = 0;
  std::memcpy(&bits, p, size);
  if (size < 8 && (bits >> (size * 8 - 1)) & 1) bits |= ~uint64_t{0} << (size * 8);  // sign
  return static_cast<double>(static_cast<int64_t>(bits));
}

// double -> float without undefined behaviour for values beyond float's range (8-byte fields).
float narrowToFloat(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (v > kMax) return std::numeric_limits<float>::infinity();
  if (v < -kMax) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(v);  // NaN stays NaN
}

// PCD "rgb" is a float whose bytes hold 0x00RRGGBB.
float redOfPackedRgb(double packed_as_float, char type) {
  uint32_t bits;
  if (type == 'F') {
    const float f = narrowToFloat(packed_as_float);
    std::memcpy(&bits, &f, 4);
  } else {
    bits = packed_as_float >= 0 && packed_as_float < 4294967296.0
               ? static_cast<uint32_t>(packed_as_float)
               : 0u;
  }
  return static_cast<float>((bits >> 16) & 0xFF) / 255.f;
}

// One ASCII value: a whole decimal number, or nan / inf as PCD writers print them.
bool parseAsciiValue(const std::string& token, double& out) {
  const char* begin = token.c_str();
  char* end = nullptr;
  out = std::strtod(begin, &end);
  return !token.empty() && end == begin + token.size();
}

}  // namespace

Result<Scan> parseKittiBin(const std::string& bytes, const std::string& origin) {
  if (Status s = checkNonEmpty(origin, bytes); !s) return s.error();
  if (bytes.size() % sizeof(LidarPoint) != 0) return sizeError(origin, bytes.size(), 16);
  Scan scan;
  scan.source_path = origin;
  scan.sensor = SensorHint::kHdl64;
  scan.points.resize(bytes.size() / sizeof(LidarPoint));
  std::memcpy(scan.points.data(), bytes.data(), bytes.size());
  return scan;
}

Result<Scan> parseNuScenesBin(const std::string& bytes, const std::string& origin) {
  if (Status s = checkNonEmpty(origin, bytes); !s) return s.error();
  constexpr std::size_t kRecord = 5 * sizeof(float);
  if (bytes.size() % kRecord != 0) return sizeError(origin, bytes.size(), kRecord);
  const std::size_t n = bytes.size() / kRecord;
  Scan scan;
  scan.source_path = origin;
  scan.sensor = SensorHint::kNuScenes32;
  scan.points.resize(n);
  scan.rings.resize(n);
  const char* p = bytes.data();
  for (std::size_t i = 0; i < n; ++i, p += kRecord) {
    float v[5];
    std::memcpy(v, p, kRecord);
    scan.points[i] = LidarPoint{v[0], v[1], v[2], v[3] / 255.f};
    if (!(v[4] >= 0.f && v[4] < 65536.f)) {
      return badInput(origin + ": point " + std::to_string(i) + " has ring index " +
                      std::to_string(v[4]) + ", expected 0..31");
    }
    scan.rings[i] = static_cast<uint16_t>(v[4]);
  }
  return scan;
}

Result<Scan> parsePcd(const std::string& bytes, const std::string& path) {
  if (Status s = checkNonEmpty(path, bytes); !s) return s.error();
  auto header = parsePcdHeader(path, bytes);
  if (!header) return header.error();
  const PcdHeader& h = *header;
  const int ix = h.fieldIndex("x"), iy = h.fieldIndex("y"), iz = h.fieldIndex("z");
  const int ii = h.fieldIndex("intensity");
  const int irgb = ii < 0 ? h.fieldIndex("rgb") : -1;
  std::vector<std::size_t> offset(h.fields.size() + 1, 0);
  std::size_t values_per_point = 0;
  for (std::size_t f = 0; f < h.fields.size(); ++f) {
    offset[f + 1] = offset[f] + static_cast<std::size_t>(h.sizes[f]) * h.counts[f];
    values_per_point += static_cast<std::size_t>(h.counts[f]);
  }
  // The data must be able to hold the points before any memory is taken for them: a binary
  // record per point, or at least one character and one separator per ASCII value.
  const std::size_t available = bytes.size() - h.data_offset;
  const bool binary = h.data == "binary";
  const std::size_t per_point = binary ? offset.back() : 2 * values_per_point;
  const std::size_t can_hold = (available + (binary ? 0 : 1)) / per_point;
  if (h.points > can_hold) {
    return badInput(path + ": PCD " + h.data + " data of " + std::to_string(available) +
                    " bytes at offset " + std::to_string(h.data_offset) + " holds at most " +
                    std::to_string(can_hold) + " points, header says " + std::to_string(h.points) +
                    " (truncated)");
  }
  Scan scan;
  scan.source_path = path;
  scan.points.resize(h.points);
  auto fill = [&](std::size_t i, const std::vector<double>& v) {
    LidarPoint& p = scan.points[i];
    p.x = narrowToFloat(v[ix]);
    p.y = narrowToFloat(v[iy]);
    p.z = narrowToFloat(v[iz]);
    if (ii >= 0) p.intensity = narrowToFloat(v[ii]);
    if (irgb >= 0) p.intensity = redOfPackedRgb(v[irgb], h.types[irgb]);
  };
  std::vector<double> values(h.fields.size());
  if (binary) {
    const std::size_t record = offset.back();
    const char* base = bytes.data() + h.data_offset;
    for (std::size_t i = 0; i < h.points; ++i) {
      for (std::size_t f = 0; f < h.fields.size(); ++f) {
        values[f] = readScalar(base + i * record + offset[f], h.types[f], h.sizes[f]);
      }
      fill(i, values);
    }
  } else {
    std::istringstream text(bytes.substr(h.data_offset));
    for (std::size_t i = 0; i < h.points; ++i) {
      for (std::size_t f = 0; f < h.fields.size(); ++f) {
        for (int c = 0; c < h.counts[f]; ++c) {  // keep the first element only
          std::string token;
          if (!(text >> token)) {
            return badInput(path + ": PCD ascii data ends at point " + std::to_string(i) +
                            ", header says " + std::to_string(h.points));
          }
          double v = 0;
          if (!parseAsciiValue(token, v)) {
            return badInput(path + ": PCD ascii point " + std::to_string(i) + " field '" +
                            h.fields[f] + "' has '" + token.substr(0, 40) +
                            "', expected a number (or nan)");
          }
          if (c == 0) values[f] = v;
        }
      }
      fill(i, values);
    }
  }
  return scan;
}

Result<Scan> readKittiBin(const std::string& path) {
  auto bytes = readWholeFile(path);
  if (!bytes) return bytes.error();
  return parseKittiBin(*bytes, path);
}

Result<Scan> readNuScenesBin(const std::string& path) {
  auto bytes = readWholeFile(path);
  if (!bytes) return bytes.error();
  return parseNuScenesBin(*bytes, path);
}

Result<Scan> readPcd(const std::string& path) {
  auto bytes = readWholeFile(path);
  if (!bytes) return bytes.error();
  return parsePcd(*bytes, path);
}

PointCloudFormat detectPointCloudFormat(const std::string& path) {
  if (endsWith(path, ".pcd.bin")) return PointCloudFormat::kNuScenesBin;
  if (endsWith(path, ".pcd")) return PointCloudFormat::kPcd;
  return PointCloudFormat::kKittiBin;
}

Result<Scan> readPointCloud(const std::string& path, PointCloudFormat format) {
  if (format == PointCloudFormat::kAuto) format = detectPointCloudFormat(path);
  switch (format) {
    case PointCloudFormat::kNuScenesBin:
      return readNuScenesBin(path);
    case PointCloudFormat::kPcd:
      return readPcd(path);
    default:
      return readKittiBin(path);
  }
}

}  // namespace lps

#include "model/io/PointCloudReaders.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

#include "model/io/AtomicFile.h"

namespace lps {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Result<std::string> readNonEmpty(const std::string& path) {
  auto bytes = readWholeFile(path);
  if (!bytes) return bytes.error();
  if (bytes->empty()) return badInput(path + ": file is empty (0 points)");
  return bytes;
}

Error sizeError(const std::string& path, std::size_t size, std::size_t record) {
  std::ostringstream m;
  m << path << ": size " << size << " bytes is not a multiple of " << record
    << " bytes per point; the file is truncated or not this format (" << size % record
    << " trailing bytes at offset " << size - size % record << ")";
  return badInput(m.str());
}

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

Result<PcdHeader> parsePcdHeader(const std::string& path, const std::string& bytes) {
  PcdHeader h;
  std::size_t pos = 0;
  std::size_t width = 0, height = 1;
  while (pos < bytes.size()) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) break;
    std::istringstream line(bytes.substr(pos, eol - pos));
    pos = eol + 1;
    std::string key;
    line >> key;
    if (key.empty() || key[0] == '#') continue;
    if (key == "FIELDS") {
      for (std::string f; line >> f;) h.fields.push_back(f);
    } else if (key == "SIZE") {
      for (int v; line >> v;) h.sizes.push_back(v);
    } else if (key == "TYPE") {
      for (char v; line >> v;) h.types.push_back(v);
    } else if (key == "COUNT") {
      for (int v; line >> v;) h.counts.push_back(v);
    } else if (key == "WIDTH") {
      line >> width;
    } else if (key == "HEIGHT") {
      line >> height;
    } else if (key == "POINTS") {
      line >> h.points;
    } else if (key == "DATA") {
      line >> h.data;
      h.data_offset = pos;
      break;
    }
  }
  if (h.data.empty()) return badInput(path + ": PCD header has no DATA line");
  if (h.points == 0) h.points = width * height;
  if (h.counts.empty()) h.counts.assign(h.fields.size(), 1);
  if (h.sizes.size() != h.fields.size() || h.types.size() != h.fields.size() ||
      h.counts.size() != h.fields.size()) {
    return badInput(path + ": PCD header FIELDS/SIZE/TYPE/COUNT lengths differ");
  }
  for (const char* f : {"x", "y", "z"}) {
    if (h.fieldIndex(f) < 0) return badInput(path + ": PCD has no field '" + f + "'");
  }
  if (h.data != "ascii" && h.data != "binary") {
    return badInput(path + ": PCD DATA " + h.data + " is not supported (use ascii or binary)");
  }
  return h;
}

// Reads one scalar of a PCD field as double, whatever its stored type.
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
  int64_t v = 0;
  std::memcpy(&v, p, size);
  if (size < 8 && (v >> (size * 8 - 1)) & 1) v -= (int64_t{1} << (size * 8));
  return static_cast<double>(v);
}

// PCD "rgb" is a float whose bytes hold 0x00RRGGBB.
float redOfPackedRgb(double packed_as_float, char type) {
  uint32_t bits;
  if (type == 'F') {
    const float f = static_cast<float>(packed_as_float);
    std::memcpy(&bits, &f, 4);
  } else {
    bits = static_cast<uint32_t>(packed_as_float);
  }
  return static_cast<float>((bits >> 16) & 0xFF) / 255.f;
}

}  // namespace

Result<Scan> readKittiBin(const std::string& path) {
  auto bytes = readNonEmpty(path);
  if (!bytes) return bytes.error();
  if (bytes->size() % sizeof(LidarPoint) != 0) return sizeError(path, bytes->size(), 16);
  Scan scan;
  scan.source_path = path;
  scan.sensor = SensorHint::kHdl64;
  scan.points.resize(bytes->size() / sizeof(LidarPoint));
  std::memcpy(scan.points.data(), bytes->data(), bytes->size());
  return scan;
}

Result<Scan> readNuScenesBin(const std::string& path) {
  auto bytes = readNonEmpty(path);
  if (!bytes) return bytes.error();
  constexpr std::size_t kRecord = 5 * sizeof(float);
  if (bytes->size() % kRecord != 0) return sizeError(path, bytes->size(), kRecord);
  const std::size_t n = bytes->size() / kRecord;
  Scan scan;
  scan.source_path = path;
  scan.sensor = SensorHint::kNuScenes32;
  scan.points.resize(n);
  scan.rings.resize(n);
  const char* p = bytes->data();
  for (std::size_t i = 0; i < n; ++i, p += kRecord) {
    float v[5];
    std::memcpy(v, p, kRecord);
    scan.points[i] = LidarPoint{v[0], v[1], v[2], v[3] / 255.f};
    if (!(v[4] >= 0.f && v[4] < 65536.f)) {
      return badInput(path + ": point " + std::to_string(i) + " has ring index " +
                      std::to_string(v[4]) + ", expected 0..31");
    }
    scan.rings[i] = static_cast<uint16_t>(v[4]);
  }
  return scan;
}

Result<Scan> readPcd(const std::string& path) {
  auto bytes = readNonEmpty(path);
  if (!bytes) return bytes.error();
  auto header = parsePcdHeader(path, *bytes);
  if (!header) return header.error();
  const PcdHeader& h = *header;
  const int ix = h.fieldIndex("x"), iy = h.fieldIndex("y"), iz = h.fieldIndex("z");
  const int ii = h.fieldIndex("intensity");
  const int irgb = ii < 0 ? h.fieldIndex("rgb") : -1;
  std::vector<std::size_t> offset(h.fields.size() + 1, 0);
  for (std::size_t f = 0; f < h.fields.size(); ++f) {
    offset[f + 1] = offset[f] + static_cast<std::size_t>(h.sizes[f]) * h.counts[f];
  }
  Scan scan;
  scan.source_path = path;
  scan.points.resize(h.points);
  auto fill = [&](std::size_t i, const std::vector<double>& v) {
    LidarPoint& p = scan.points[i];
    p.x = static_cast<float>(v[ix]);
    p.y = static_cast<float>(v[iy]);
    p.z = static_cast<float>(v[iz]);
    if (ii >= 0) p.intensity = static_cast<float>(v[ii]);
    if (irgb >= 0) p.intensity = redOfPackedRgb(v[irgb], h.types[irgb]);
  };
  std::vector<double> values(h.fields.size());
  if (h.data == "binary") {
    const std::size_t record = offset.back();
    const std::size_t available = bytes->size() - h.data_offset;
    if (available < record * h.points) {
      return badInput(path + ": PCD binary data holds " + std::to_string(available / record) +
                      " points, header says " + std::to_string(h.points) + " (truncated)");
    }
    const char* base = bytes->data() + h.data_offset;
    for (std::size_t i = 0; i < h.points; ++i) {
      for (std::size_t f = 0; f < h.fields.size(); ++f) {
        values[f] = readScalar(base + i * record + offset[f], h.types[f], h.sizes[f]);
      }
      fill(i, values);
    }
  } else {
    std::istringstream text(bytes->substr(h.data_offset));
    for (std::size_t i = 0; i < h.points; ++i) {
      for (std::size_t f = 0; f < h.fields.size(); ++f) {
        std::string token, extra;
        if (!(text >> token)) {
          return badInput(path + ": PCD ascii data ends at point " + std::to_string(i) +
                          ", header says " + std::to_string(h.points));
        }
        for (int c = 1; c < h.counts[f]; ++c) text >> extra;  // keep the first element only
        try {
          values[f] = std::stod(token);
        } catch (...) {
          values[f] = std::numeric_limits<double>::quiet_NaN();  // "nan" is valid PCD
        }
      }
      fill(i, values);
    }
  }
  return scan;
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

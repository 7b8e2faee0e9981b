#include "model/jobs/PanopticTallyFile.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace lps {
namespace {

constexpr const char* kMagic = "lps-panoptic-tallies 1";

// Reads whitespace-separated tokens, with the line of the current one for messages.
class TokenReader {
 public:
  TokenReader(const std::string& text, std::string source) : source_(std::move(source)) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines_.push_back(line);
  }

  Error error(const std::string& what) const {
    return badInput(source_ + ": line " + std::to_string(line_ + 1) + ": " + what);
  }

  // The rest of the current line after `key`, then moves to the next line.
  Result<std::string> keyedLine(const std::string& key) {
    skipEmptyLines();
    if (line_ >= lines_.size()) return error("expected '" + key + "', found the end of the file");
    const std::string& l = lines_[line_];
    if (l.compare(0, key.size() + 1, key + " ") != 0) {
      return error("expected '" + key + " ...', found '" + l + "'");
    }
    std::string rest = l.substr(key.size() + 1);
    ++line_;
    column_ = 0;
    return rest;
  }

  // Starts reading tokens from the line that begins with `key`.
  Status beginKey(const std::string& key) {
    auto rest = keyedLine(key);
    if (!rest) return rest.error();
    --line_;
    column_ = key.size() + 1;
    return Status::ok();
  }

  Result<int64_t> integer() {
    auto token = next();
    if (!token) return token.error();
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(token->c_str(), &end, 10);
    if (errno || end == token->c_str() || *end)
      return error("expected an integer, got '" + *token + "'");
    return static_cast<int64_t>(v);
  }

  Result<double> real() {
    auto token = next();
    if (!token) return token.error();
    char* end = nullptr;
    const double v = std::strtod(token->c_str(), &end);
    if (end == token->c_str() || *end) return error("expected a number, got '" + *token + "'");
    return v;
  }

  // Ends the current line; fails when tokens are left on it.
  Status endLine() {
    if (line_ < lines_.size()) {
      const std::string& l = lines_[line_];
      while (column_ < l.size() && l[column_] == ' ') ++column_;
      if (column_ < l.size()) return error("unexpected '" + l.substr(column_) + "'");
    }
    ++line_;
    column_ = 0;
    return Status::ok();
  }

 private:
  void skipEmptyLines() {
    while (line_ < lines_.size() && lines_[line_].empty()) ++line_;
  }

  Result<std::string> next() {
    if (line_ >= lines_.size()) return error("unexpected end of the file");
    const std::string& l = lines_[line_];
    while (column_ < l.size() && l[column_] == ' ') ++column_;
    if (column_ >= l.size()) return error("the line ends early");
    const std::size_t start = column_;
    while (column_ < l.size() && l[column_] != ' ') ++column_;
    return l.substr(start, column_ - start);
  }

  std::string source_;
  std::vector<std::string> lines_;
  std::size_t line_ = 0;
  std::size_t column_ = 0;
};

Status readIntegers(TokenReader& r, const std::string& key, std::vector<int64_t>& values) {
  if (Status s = r.beginKey(key); !s) return s;
  for (int64_t& v : values) {
    auto read = r.integer();
    if (!read) return read.error();
    v = *read;
  }
  return r.endLine();
}

Result<int64_t> readScalar(TokenReader& r, const std::string& key) {
  if (Status s = r.beginKey(key); !s) return s.error();
  auto v = r.integer();
  if (!v) return v.error();
  if (Status s = r.endLine(); !s) return s.error();
  return *v;
}

Status readUnknownIds(TokenReader& r, const std::string& key, std::map<uint32_t, int64_t>& ids) {
  if (Status s = r.beginKey(key); !s) return s;
  auto n = r.integer();
  if (!n) return n.error();
  for (int64_t i = 0; i < *n; ++i) {
    auto id = r.integer();
    if (!id) return id.error();
    auto points = r.integer();
    if (!points) return points.error();
    ids[static_cast<uint32_t>(*id)] = *points;
  }
  return r.endLine();
}

void writeIntegers(std::ostringstream& out, const std::string& key,
                   const std::vector<int64_t>& values) {
  out << key;
  for (int64_t v : values) out << " " << v;
  out << "\n";
}

void writeUnknownIds(std::ostringstream& out, const std::string& key,
                     const std::map<uint32_t, int64_t>& ids) {
  out << key << " " << ids.size();
  for (const auto& [id, points] : ids) out << " " << id << " " << points;
  out << "\n";
}

}  // namespace

bool PanopticTallies::complete() const {
  if (static_cast<int64_t>(counts.scan_iou_sums.size()) != evaluation_scans) return false;
  // Positions are map keys (distinct, ascending): all inside the range means all present.
  return counts.scan_iou_sums.empty() ||
         (counts.scan_iou_sums.begin()->first == 0 &&
          counts.scan_iou_sums.rbegin()->first == evaluation_scans - 1);
}

std::string hexDouble(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", v);
  return buffer;
}

std::string serialisePanopticTallies(const PanopticTallies& t) {
  const PanopticCounts& c = t.counts;
  std::ostringstream out;
  out << kMagic << "\n"
      << "schema " << t.schema_name << "\n"
      << "min_points " << t.min_points << "\n"
      << "evaluation_scans " << t.evaluation_scans << "\n"
      << "classes " << c.num_classes << "\n"
      << "scans " << c.scans << "\n"
      << "points " << c.points << "\n"
      << "evaluated_points " << c.evaluated_points << "\n";
  writeIntegers(out, "confusion", c.confusion);
  writeIntegers(out, "tp", c.tp);
  writeIntegers(out, "fp", c.fp);
  writeIntegers(out, "fn", c.fn);
  writeUnknownIds(out, "unknown_gt", c.unknown_gt_ids);
  writeUnknownIds(out, "unknown_pred", c.unknown_pred_ids);
  out << "scan_iou_sums " << c.scan_iou_sums.size() << "\n";
  for (const auto& [position, sums] : c.scan_iou_sums) {
    out << position;
    for (double v : sums) out << " " << hexDouble(v);
    out << "\n";
  }
  return out.str();
}

Result<PanopticTallies> parsePanopticTallies(const std::string& text, const std::string& source) {
  if (text.compare(0, std::string(kMagic).size(), kMagic) != 0) {
    return badInput(source +
                    ": not a panoptic tallies file (written by lps eval --tallies-out); "
                    "expected it to begin with '" +
                    kMagic + "'");
  }
  TokenReader r(text.substr(std::string(kMagic).size()), source);
  PanopticTallies t;
  auto schema = r.keyedLine("schema");
  if (!schema) return schema.error();
  t.schema_name = *schema;
  auto min_points = readScalar(r, "min_points");
  if (!min_points) return min_points.error();
  t.min_points = static_cast<int>(*min_points);
  auto evaluation_scans = readScalar(r, "evaluation_scans");
  if (!evaluation_scans) return evaluation_scans.error();
  t.evaluation_scans = *evaluation_scans;
  auto classes = readScalar(r, "classes");
  if (!classes) return classes.error();
  if (*classes < 1 || *classes > 65536) return r.error("implausible class count");
  PanopticCounts c(static_cast<int>(*classes));
  for (auto [key, field] : {std::pair<const char*, int64_t*>{"scans", &c.scans},
                            {"points", &c.points},
                            {"evaluated_points", &c.evaluated_points}}) {
    auto v = readScalar(r, key);
    if (!v) return v.error();
    *field = *v;
  }
  for (auto [key, field] :
       {std::pair<const char*, std::vector<int64_t>*>{"confusion", &c.confusion},
        {"tp", &c.tp},
        {"fp", &c.fp},
        {"fn", &c.fn}}) {
    if (Status s = readIntegers(r, key, *field); !s) return s.error();
  }
  if (Status s = readUnknownIds(r, "unknown_gt", c.unknown_gt_ids); !s) return s.error();
  if (Status s = readUnknownIds(r, "unknown_pred", c.unknown_pred_ids); !s) return s.error();
  auto positions = readScalar(r, "scan_iou_sums");
  if (!positions) return positions.error();
  for (int64_t i = 0; i < *positions; ++i) {
    auto position = r.integer();
    if (!position) return position.error();
    if (*position < 0 || *position >= t.evaluation_scans) {
      return r.error("scan position " + std::to_string(*position) + " outside 0.." +
                     std::to_string(t.evaluation_scans - 1));
    }
    std::vector<double> sums(c.num_classes);
    for (double& v : sums) {
      auto read = r.real();
      if (!read) return read.error();
      v = *read;
    }
    if (!c.scan_iou_sums.emplace(*position, sums).second) {
      return r.error("scan position " + std::to_string(*position) + " appears twice");
    }
    if (Status s = r.endLine(); !s) return s.error();
  }
  t.counts = std::move(c);
  return t;
}

Status mergePanopticTallies(PanopticTallies& whole, const PanopticTallies& part,
                            const std::string& part_source) {
  auto differs = [&](const std::string& what, const std::string& mine, const std::string& theirs) {
    return badInput(part_source + ": tallies of another evaluation (" + what + " " + theirs +
                    ", expected " + mine + ")");
  };
  if (part.schema_name != whole.schema_name) {
    return differs("schema", whole.schema_name, part.schema_name);
  }
  if (part.min_points != whole.min_points) {
    return differs("min_points", std::to_string(whole.min_points), std::to_string(part.min_points));
  }
  if (part.evaluation_scans != whole.evaluation_scans) {
    return differs("scan count", std::to_string(whole.evaluation_scans),
                   std::to_string(part.evaluation_scans));
  }
  for (const auto& entry : part.counts.scan_iou_sums) {
    if (whole.counts.scan_iou_sums.count(entry.first)) {
      return badInput(part_source + ": scan position " + std::to_string(entry.first) +
                      " is already counted (the same shard given twice?)");
    }
  }
  return whole.counts.merge(part.counts);
}

}  // namespace lps

#include "inference/pseudo/PseudoSearchTallies.h"

#include <cstdlib>
#include <sstream>

namespace lps::inference {
namespace {

constexpr const char* kMagic = "lps-pseudo-search-tallies 1";

PanopticTallies talliesOfPoint(const PseudoSearchTallies& t, std::size_t point) {
  return {t.schema_name, t.min_points, t.search_scans, t.counts[point]};
}

// Reads the text line by line, and blocks of a given byte count.
class Reader {
 public:
  Reader(const std::string& text, std::string source) : text_(text), source_(std::move(source)) {}

  Error error(const std::string& what) const {
    return badInput(source_ + ": pseudo search tallies, line " + std::to_string(line_) + ": " +
                    what);
  }

  // The words of the next line, which must start with `key` and hold `words` words after it.
  Result<std::vector<std::string>> keyed(const std::string& key, std::size_t words) {
    auto l = line();
    if (!l) return l.error();
    std::istringstream in(*l);
    std::string word;
    std::vector<std::string> found;
    in >> word;
    if (word != key) return error("expected '" + key + "', found '" + *l + "'");
    while (in >> word) found.push_back(word);
    if (found.size() != words) {
      return error("'" + key + "' needs " + std::to_string(words) + " values: '" + *l + "'");
    }
    return found;
  }

  Result<std::string> line() {
    if (at_ >= text_.size()) return error("unexpected end");
    const std::size_t end = text_.find('\n', at_);
    if (end == std::string::npos) return error("unterminated line");
    std::string l = text_.substr(at_, end - at_);
    at_ = end + 1;
    ++line_;
    return l;
  }

  Result<std::string> block(std::size_t bytes) {
    if (at_ + bytes > text_.size()) return error("truncated tally block");
    std::string b = text_.substr(at_, bytes);
    at_ += bytes;
    for (char c : b) line_ += c == '\n';
    return b;
  }

  bool atEnd() const { return at_ == text_.size(); }

 private:
  const std::string& text_;
  std::string source_;
  std::size_t at_ = 0;
  int line_ = 0;
};

Result<int64_t> integerOf(const Reader& r, const std::string& word) {
  char* end = nullptr;
  const long long v = std::strtoll(word.c_str(), &end, 10);
  if (end == word.c_str() || *end || v < 0) return r.error("expected a count, got '" + word + "'");
  return static_cast<int64_t>(v);
}

Result<double> realOf(const Reader& r, const std::string& word) {
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || *end) return r.error("expected a number, got '" + word + "'");
  return v;
}

}  // namespace

std::string serialiseSearchTallies(const PseudoSearchTallies& t) {
  std::string text = std::string(kMagic) + "\n";
  text += "grid_key " + t.grid_key + "\n";
  text += "grid_points " + std::to_string(t.counts.size()) + "\n";
  text += "detection_runs " + std::to_string(t.detection_runs) + "\n";
  text += "network_seconds " + hexDouble(t.network_seconds) + "\n";
  text += "post_processing_seconds " + hexDouble(t.post_processing_seconds) + "\n";
  for (std::size_t i = 0; i < t.counts.size(); ++i) {
    const std::string block = serialisePanopticTallies(talliesOfPoint(t, i));
    text += "point " + hexDouble(t.seconds[i]) + " " + std::to_string(block.size()) + "\n";
    text += block;
  }
  return text;
}

Result<PseudoSearchTallies> parseSearchTallies(const std::string& text, const std::string& source) {
  Reader r(text, source);
  auto magic = r.line();
  if (!magic || *magic != kMagic) {
    return badInput(source + ": not pseudo search tallies (expected '" + kMagic + "' first)");
  }
  PseudoSearchTallies t;
  auto key = r.keyed("grid_key", 1);
  if (!key) return key.error();
  t.grid_key = (*key)[0];
  auto points = r.keyed("grid_points", 1);
  if (!points) return points.error();
  auto point_count = integerOf(r, (*points)[0]);
  if (!point_count) return point_count.error();
  auto runs = r.keyed("detection_runs", 1);
  if (!runs) return runs.error();
  auto run_count = integerOf(r, (*runs)[0]);
  if (!run_count) return run_count.error();
  t.detection_runs = *run_count;
  auto network = r.keyed("network_seconds", 1);
  if (!network) return network.error();
  auto network_seconds = realOf(r, (*network)[0]);
  if (!network_seconds) return network_seconds.error();
  t.network_seconds = *network_seconds;
  auto post = r.keyed("post_processing_seconds", 1);
  if (!post) return post.error();
  auto post_seconds = realOf(r, (*post)[0]);
  if (!post_seconds) return post_seconds.error();
  t.post_processing_seconds = *post_seconds;
  for (int64_t i = 0; i < *point_count; ++i) {
    auto head = r.keyed("point", 2);
    if (!head) return head.error();
    auto seconds = realOf(r, (*head)[0]);
    if (!seconds) return seconds.error();
    auto bytes = integerOf(r, (*head)[1]);
    if (!bytes) return bytes.error();
    auto block = r.block(static_cast<std::size_t>(*bytes));
    if (!block) return block.error();
    auto point = parsePanopticTallies(*block, source + " (grid point " + std::to_string(i) + ")");
    if (!point) return point.error();
    if (i == 0) {
      t.schema_name = point->schema_name;
      t.min_points = point->min_points;
      t.search_scans = point->evaluation_scans;
    } else if (point->schema_name != t.schema_name || point->min_points != t.min_points ||
               point->evaluation_scans != t.search_scans) {
      return r.error("grid point " + std::to_string(i) + " is of another evaluation");
    }
    t.counts.push_back(std::move(point->counts));
    t.seconds.push_back(*seconds);
  }
  if (!r.atEnd()) return r.error("unexpected text after the last grid point");
  return t;
}

Status mergeSearchTallies(PseudoSearchTallies& whole, const PseudoSearchTallies& part,
                          const std::string& part_source) {
  if (part.grid_key != whole.grid_key || part.counts.size() != whole.counts.size()) {
    return badInput(part_source + ": tallies of another grid (" +
                    std::to_string(part.counts.size()) + " points, key " + part.grid_key +
                    "; expected " + std::to_string(whole.counts.size()) + ", key " +
                    whole.grid_key + ")");
  }
  for (std::size_t i = 0; i < whole.counts.size(); ++i) {
    PanopticTallies merged = talliesOfPoint(whole, i);
    const Status s = mergePanopticTallies(merged, talliesOfPoint(part, i), part_source);
    if (!s) return s;
    whole.counts[i] = std::move(merged.counts);
    whole.seconds[i] += part.seconds[i];
  }
  whole.detection_runs += part.detection_runs;
  whole.network_seconds += part.network_seconds;
  whole.post_processing_seconds += part.post_processing_seconds;
  return Status::ok();
}

bool searchTalliesComplete(const PseudoSearchTallies& t) {
  for (std::size_t i = 0; i < t.counts.size(); ++i) {
    if (!talliesOfPoint(t, i).complete()) return false;
  }
  return true;
}

}  // namespace lps::inference

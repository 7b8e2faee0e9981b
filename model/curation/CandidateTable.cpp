#include "model/curation/CandidateTable.h"

#include <map>
#include <sstream>

#include "model/io/AtomicFile.h"

namespace lps {
namespace {

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

template <class T>
bool parseNumber(const std::string& text, T& value) {
  std::istringstream in(text);
  in >> value;
  return !in.fail() && in.peek() == std::char_traits<char>::eof();
}

}  // namespace

Result<std::vector<PseudoCandidate>> parseCandidateTable(const std::string& text,
                                                         const std::string& source_name) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) return badInput(source_name + ": empty, expected a header row");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::map<std::string, std::size_t> column;
  const std::vector<std::string> header = splitCells(line);
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  for (const char* needed :
       {"scan", "instance_id", "class", "raw_class", "learning_class", "score", "points"}) {
    if (!column.count(needed)) {
      return badInput(source_name + ": header has no column '" + needed + "'");
    }
  }
  std::vector<PseudoCandidate> rows;
  for (int line_number = 2; std::getline(in, line); ++line_number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = splitCells(line);
    const std::string where = source_name + ":" + std::to_string(line_number) + ": ";
    if (cells.size() != header.size()) {
      return badInput(where + std::to_string(cells.size()) + " cells, the header has " +
                      std::to_string(header.size()));
    }
    PseudoCandidate c;
    c.frame = cells[column["scan"]];
    c.class_name = cells[column["class"]];
    bool ok = parseNumber(cells[column["instance_id"]], c.instance_id) &&
              parseNumber(cells[column["raw_class"]], c.raw_class) &&
              parseNumber(cells[column["learning_class"]], c.learning_class) &&
              parseNumber(cells[column["score"]], c.score) &&
              parseNumber(cells[column["points"]], c.points);
    if (ok && column.count("mean_confidence")) {
      ok = parseNumber(cells[column["mean_confidence"]], c.mean_confidence);
    }
    if (!ok) return badInput(where + "a number column does not hold a number");
    if (c.instance_id == 0 || c.instance_id > 0xFFFFu || c.raw_class > 0xFFFFu) {
      return badInput(where + "instance id or raw class out of the .label range");
    }
    if (column.count("status")) c.status = cells[column["status"]];
    rows.push_back(std::move(c));
  }
  return rows;
}

Result<std::vector<PseudoCandidate>> readCandidateTable(const std::string& path) {
  auto text = readWholeFile(path);
  if (!text) return text.error();
  return parseCandidateTable(*text, path);
}

}  // namespace lps

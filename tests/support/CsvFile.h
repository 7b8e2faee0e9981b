#pragma once
// The rows of a comma-separated file as the tests read the tables lps writes (no quoting; a
// trailing comma is an empty last cell).

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace lps::test {

inline std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace lps::test

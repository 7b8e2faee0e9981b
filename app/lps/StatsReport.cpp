#include "app/lps/StatsReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace lps::cli {
namespace {

// ---- JSON ----------------------------------------------------------------------------------

// NaN (a figure without values) becomes null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json distributionJson(const Distribution& d) {
  return {{"count", d.count},
          {"mean", number(d.mean)},
          {"p10", number(d.p10)},
          {"p50", number(d.p50)},
          {"p90", number(d.p90)}};
}

nlohmann::json classJson(const ClassStatistics& c) {
  nlohmann::json j = {{"learning_id", c.learning_id},
                      {"thing", c.thing},
                      {"points", c.points},
                      {"share", c.share},
                      {"range", distributionJson(c.range)},
                      {"remission", distributionJson(c.remission)},
                      {"height", distributionJson(c.height)}};
  if (c.thing) {
    j["instances"] = c.instances;
    j["instances_per_scan"] = distributionJson(c.instances_per_scan);
    j["points_per_instance"] = distributionJson(c.points_per_instance);
  }
  return j;
}

// ---- Text tables ---------------------------------------------------------------------------

struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  // First column left-aligned, the others right-aligned, two spaces apart.
  void print(std::ostream& out) const {
    std::vector<std::size_t> width(header.size(), 0);
    auto widen = [&](const std::vector<std::string>& row) {
      for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) {
        width[c] = std::max(width[c], row[c].size());
      }
    };
    widen(header);
    for (const auto& row : rows) widen(row);
    auto line = [&](const std::vector<std::string>& row) {
      std::string text;
      for (std::size_t c = 0; c < row.size(); ++c) {
        const std::string pad(width[c] - row[c].size(), ' ');
        text += c == 0 ? row[c] + pad : "  " + pad + row[c];
      }
      text.erase(text.find_last_not_of(' ') + 1);
      out << text << "\n";
    };
    line(header);
    for (const auto& row : rows) line(row);
    out << "\n";
  }
};

std::string formatNumber(double v, int decimals, bool sign = false) {
  if (!std::isfinite(v)) return "-";
  char text[48];
  std::snprintf(text, sizeof text, sign ? "%+.*f" : "%.*f", decimals, v);
  return text;
}

// How a figure is shown: scaled (100 for percent) with a number of decimals.
struct Format {
  double scale = 1.0;
  int decimals = 2;
};

// Cells of figures, from one dataset's figures or from a comparison.
class FigureCells {
 public:
  explicit FigureCells(const DatasetStatistics& s) {
    for (const Figure& f : flattenFigures(s)) values_[f.key] = f.value;
  }
  explicit FigureCells(const StatisticsComparison& c) : comparison_(&c) {}

  std::vector<std::string> headers(const std::string& title, bool share) const {
    if (!comparison_) return {title};
    std::vector<std::string> h = {title, "other", "diff"};
    if (share) h.push_back("rel");
    return h;
  }

  std::vector<std::string> cells(const std::string& key, const Format& f, bool share) const {
    if (!comparison_) {
      const auto it = values_.find(key);
      return {formatNumber(it == values_.end() ? NAN : it->second * f.scale, f.decimals)};
    }
    const FigureDifference d = comparison_->at(key);
    std::vector<std::string> c = {formatNumber(d.value * f.scale, f.decimals),
                                  formatNumber(d.other * f.scale, f.decimals),
                                  formatNumber(d.absolute * f.scale, f.decimals, true)};
    if (share)
      c.push_back(std::isfinite(d.relative) ? formatNumber(100.0 * d.relative, 1, true) + "%"
                                            : "-");
    return c;
  }

 private:
  std::map<std::string, double> values_;
  const StatisticsComparison* comparison_ = nullptr;
};

void append(std::vector<std::string>& to, const std::vector<std::string>& cells) {
  to.insert(to.end(), cells.begin(), cells.end());
}

void printSummary(std::ostream& out, const FigureCells& cells) {
  TextTable t;
  t.header = {"figure"};
  append(t.header, cells.headers("value", true));
  struct Row {
    const char* label;
    const char* key;
    Format format;
    bool share;
  };
  const Row rows[] = {{"scans", "scans", {1.0, 0}, false},
                      {"points", "points", {1.0, 0}, false},
                      {"points per scan, mean", "points_per_scan.mean", {1.0, 0}, false},
                      {"points per scan, p10", "points_per_scan.p10", {1.0, 0}, false},
                      {"points per scan, p50", "points_per_scan.p50", {1.0, 0}, false},
                      {"points per scan, p90", "points_per_scan.p90", {1.0, 0}, false},
                      {"remission exactly 0 (%)", "zero_remission_share", {100.0, 2}, true}};
  for (const Row& r : rows) {
    std::vector<std::string> line = {r.label};
    append(line, cells.cells(r.key, r.format, r.share));
    // Only shares have a relative column; keep the table rectangular.
    while (line.size() < t.header.size()) line.push_back("");
    t.rows.push_back(line);
  }
  t.print(out);
}

void printShares(std::ostream& out, const DatasetStatistics& s, const FigureCells& cells) {
  TextTable t;
  t.header = {"class"};
  append(t.header, cells.headers("share %", true));
  append(t.header, cells.headers("points", false));
  for (const ClassStatistics& c : s.classes) {
    std::vector<std::string> line = {c.name};
    append(line, cells.cells("classes." + c.name + ".share", {100.0, 2}, true));
    append(line, cells.cells("classes." + c.name + ".points", {1.0, 0}, false));
    t.rows.push_back(line);
  }
  t.print(out);
}

// One table of a per-class distribution ("range", "remission", ...): mean and quantiles.
void printDistributions(std::ostream& out, const DatasetStatistics& s, const FigureCells& cells,
                        const std::string& measure, const std::string& title, Format format,
                        bool things_only) {
  TextTable t;
  t.header = {title};
  for (const char* stat : {"mean", "p10", "p50", "p90"})
    append(t.header, cells.headers(stat, false));
  for (const ClassStatistics& c : s.classes) {
    if (things_only && !c.thing) continue;
    std::vector<std::string> line = {c.name};
    for (const char* stat : {"mean", "p10", "p50", "p90"}) {
      append(line, cells.cells("classes." + c.name + "." + measure + "." + stat, format, false));
    }
    t.rows.push_back(line);
  }
  t.print(out);
}

void printRowTable(std::ostream& out, std::size_t rows, const FigureCells& cells) {
  TextTable t;
  t.header = {"row"};
  append(t.header, cells.headers("return rate", true));
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<std::string> line = {std::to_string(r)};
    append(line, cells.cells("row_return_rate." + std::to_string(r), {1.0, 3}, true));
    t.rows.push_back(line);
  }
  t.print(out);
}

void printTables(std::ostream& out, const DatasetStatistics& s, const FigureCells& cells,
                 std::size_t rows) {
  printSummary(out, cells);
  printShares(out, s, cells);
  printDistributions(out, s, cells, "range", "range (m)", {1.0, 2}, false);
  printDistributions(out, s, cells, "remission", "remission", {1.0, 3}, false);
  printDistributions(out, s, cells, "height", "height (m)", {1.0, 2}, false);
  printDistributions(out, s, cells, "instances_per_scan", "instances per scan", {1.0, 2}, true);
  printDistributions(out, s, cells, "points_per_instance", "points per instance", {1.0, 1}, true);
  printRowTable(out, rows, cells);
}

}  // namespace

nlohmann::json statisticsJson(const DatasetMeasurement& m) {
  const DatasetStatistics& s = m.statistics;
  const StatisticsOptions& bins = s.measured_with;
  nlohmann::json j;
  j["dataset"] = s.dataset;
  j["sequences"] = s.sequences;
  j["scans"] = s.scans;
  j["scans_without_labels"] = m.scans_without_labels;
  j["points"] = s.points;
  j["points_per_scan"] = distributionJson(s.points_per_scan);
  j["zero_remission_share"] = s.zero_remission_share;
  j["non_finite_points"] = s.non_finite_points;
  j["unknown_label_points"] = s.unknown_label_points;
  j["clamped_values"] = s.clamped_values;
  j["rows"] = s.rows;
  j["columns"] = s.columns;
  j["row_return_rate"] = s.row_return_rate;
  j["classes"] = nlohmann::json::object();
  for (const ClassStatistics& c : s.classes) j["classes"][c.name] = classJson(c);
  j["quantile_bins"] = {{"range_m", bins.range_bin},
                        {"height_m", bins.height_bin},
                        {"remission", bins.remission_bin}};
  return j;
}

nlohmann::json comparisonJson(const DatasetMeasurement& dataset, const DatasetMeasurement& other,
                              const StatisticsComparison& comparison) {
  nlohmann::json j;
  j["dataset"] = statisticsJson(dataset);
  j["other"] = statisticsJson(other);
  j["differences"] = nlohmann::json::object();
  for (const FigureDifference& d : comparison.differences()) {
    j["differences"][d.key] = {{"dataset", number(d.value)},
                               {"other", number(d.other)},
                               {"absolute", number(d.absolute)},
                               {"relative", number(d.relative)}};
  }
  return j;
}

void printStatistics(std::ostream& out, const DatasetStatistics& s) {
  out << "dataset " << s.dataset << "\n\n";
  printTables(out, s, FigureCells(s), s.row_return_rate.size());
}

void printComparison(std::ostream& out, const DatasetStatistics& dataset,
                     const DatasetStatistics& other, const StatisticsComparison& comparison) {
  out << "dataset " << dataset.dataset << "\nother   " << other.dataset
      << "\ndiff = dataset - other; rel = diff / other (shares only); shares in percent\n\n";
  printTables(out, dataset, FigureCells(comparison),
              std::max(dataset.row_return_rate.size(), other.row_return_rate.size()));
}

}  // namespace lps::cli

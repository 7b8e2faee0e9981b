// `lps info`: what a scan holds and how it unfolds.

#include <nlohmann/json.hpp>

#include "app/lps/CliSupport.h"
#include "app/lps/ScanInput.h"
#include "app/lps/Subcommands.h"
#include "model/statistics/ScanSummary.h"

namespace lps::cli {
namespace {

struct InfoOptions {
  ScanInput input;
  bool json = false;
};

nlohmann::json toJson(const ScanSummary& s) {
  nlohmann::json j;
  j["points"] = s.points;
  j["rows"] = s.rows;
  j["columns"] = s.columns;
  j["points_per_row_min"] = s.points_per_row_min;
  j["points_per_row_max"] = s.points_per_row_max;
  j["hidden_fraction"] = s.hidden_fraction;
  j["non_finite_points"] = s.non_finite_points;
  j["classes"] = nlohmann::json::object();
  for (const auto& [name, count] : s.class_counts) j["classes"][name] = count;
  j["instances"] = s.instances;
  j["unknown_label_ids"] = nlohmann::json::object();
  for (const auto& [id, count] : s.unknown_ids) j["unknown_label_ids"][std::to_string(id)] = count;
  j["warnings"] = s.warnings;
  return j;
}

void printText(const ScanSummary& s) {
  std::cout << "points              " << s.points << "\n"
            << "rows                " << s.rows << "\n"
            << "columns             " << s.columns << "\n"
            << "points per row      " << s.points_per_row_min << " - " << s.points_per_row_max
            << "\n"
            << "hidden fraction     " << s.hidden_fraction << "\n"
            << "non-finite points   " << s.non_finite_points << "\n";
  if (!s.has_labels) return;
  std::cout << "instances           " << s.instances << "\nclasses\n";
  for (const auto& [name, count] : s.class_counts) {
    std::cout << "  " << name << std::string(name.size() < 20 ? 20 - name.size() : 1, ' ') << count
              << "\n";
  }
  for (const auto& [id, count] : s.unknown_ids) {
    std::cout << "  unknown id " << id << ": " << count << "\n";
  }
}

int runInfo(const InfoOptions& o) {
  auto in = o.input.load();
  if (!in) return fail(in.error());
  ScanSummary summary = summarizeScan(in->scan, in->projected);
  if (!in->labels.empty()) {
    auto schema = loadSchemaFor(o.input.schema_path, in->scan);
    if (!schema) return fail(schema.error());
    summarizeLabels(in->labels, *schema, summary);
  }
  for (const auto& w : summary.warnings) warn(w);
  if (o.json) {
    std::cout << toJson(summary).dump(2) << "\n";
  } else {
    printText(summary);
  }
  return kSuccess;
}

}  // namespace

void addInfoCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<InfoOptions>(
      app, run, "info", "Points, rows, hidden points and classes of a scan", runInfo);
  options->input.addOptions(*cmd);
  cmd->add_flag("--json", options->json, "Print one JSON object");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addInfoCommand);

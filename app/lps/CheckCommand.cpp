// `lps check`: consistency checks of a labelled dataset (model/workflow): per scan, the problems
// with their kind, points, instance and class. Exit 0 when clean, 1 when problems were found, 2
// on bad input.

#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/workflow/DatasetConsistency.h"

namespace lps::cli {
namespace {

struct CheckOptions {
  std::string dataset;
  std::string sequences;
  std::string schema_path;
  ConsistencyOptions checks;
  bool json = false;
};

nlohmann::json classJson(const std::optional<uint32_t>& semantic) {
  return semantic ? nlohmann::json(*semantic) : nlohmann::json(nullptr);
}

nlohmann::json problemJson(const ConsistencyProblem& p, const LabelSchema& schema) {
  nlohmann::json j = {{"scan", p.scan},
                      {"kind", problemKindName(p.kind)},
                      {"points", p.points.size()},
                      {"instance", p.instance},
                      {"class", classJson(p.semantic)},
                      {"class_name", p.semantic && schema.knowsRaw(*p.semantic)
                                         ? nlohmann::json(schema.rawName(*p.semantic))
                                         : nlohmann::json(nullptr)},
                      {"other_class", classJson(p.other_semantic)},
                      {"detail", p.detail},
                      {"point_indices", p.points}};
  if (p.kind == ProblemKind::kUnlabelledShare) j["share"] = p.share;
  return j;
}

nlohmann::json thresholdsJson(const ConsistencyOptions& o) {
  return {{"split_distance_m", o.split_distance},
          {"min_instance_points", o.min_instance_points},
          {"isolation_radius_m", o.isolation_radius},
          {"isolation_min_neighbours", o.isolation_min_neighbours},
          {"max_unlabelled_share", o.max_unlabelled_share},
          {"flicker_voxel_m", o.flicker_voxel},
          {"flicker_min_points", o.flicker_min_points}};
}

std::map<std::string, std::size_t> countsPerKind(const DatasetCheckReport& report) {
  std::map<std::string, std::size_t> counts;
  for (ProblemKind k : allProblemKinds()) counts[problemKindName(k)] = 0;
  for (const auto& p : report.problems) ++counts[problemKindName(p.kind)];
  return counts;
}

void printText(std::ostream& out, const DatasetCheckReport& report) {
  for (const auto& p : report.problems) {
    out << p.scan << "  " << problemKindName(p.kind) << "  " << p.points.size() << " points";
    if (p.instance) out << "  instance " << p.instance;
    if (p.semantic) out << "  class " << *p.semantic;
    out << "  " << p.detail << "\n";
  }
  out << report.scans_checked << " scans checked, " << report.problems.size() << " problems";
  for (const auto& [kind, n] : countsPerKind(report)) {
    if (n) out << "; " << kind << " " << n;
  }
  out << "\n";
}

int runCheck(const CheckOptions& o) {
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  auto dataset = SemanticKittiDataset::open(o.dataset, parseSequenceList(o.sequences));
  if (!dataset) return fail(dataset.error());
  auto report = checkDataset(*dataset, *schema, o.checks);
  if (!report) return fail(report.error());
  if (report->scans_without_labels > 0) {
    warn(o.dataset + ": " + std::to_string(report->scans_without_labels) +
         " scans without labels/NNNNNN.label are not checked");
  }
  for (const auto& sequence : report->sequences_without_poses) {
    warn("sequence " + sequence + " has no poses.txt: class_flicker is not checked there");
  }
  if (o.json) {
    nlohmann::json problems = nlohmann::json::array();
    for (const auto& p : report->problems) problems.push_back(problemJson(p, *schema));
    const nlohmann::json j = {{"dataset", o.dataset},
                              {"scans_checked", report->scans_checked},
                              {"scans_without_labels", report->scans_without_labels},
                              {"sequences_without_poses", report->sequences_without_poses},
                              {"thresholds", thresholdsJson(o.checks)},
                              {"counts", countsPerKind(*report)},
                              {"problems", problems}};
    std::cout << j.dump(2) << "\n";
  } else {
    printText(std::cout, *report);
  }
  return report->problems.empty() ? kSuccess : 1;
}

}  // namespace

void addCheckCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<CheckOptions>(
      app, run, "check",
      "Consistency checks of labels: instance ids vs thing/stuff classes, instances over several "
      "classes, in distant pieces or too small, isolated labelled points, unlabelled share, "
      "label files that do not fit their scan, unknown raw ids, and in sequences instance ids "
      "changing class and class flicker between registered scans. Exit 0 clean, 1 problems "
      "found, 2 bad input",
      runCheck);
  ConsistencyOptions& c = options->checks;
  cmd->add_option("dataset", options->dataset,
                  "DATASET with sequences/NN/{velodyne,labels}/ (or one sequence folder)")
      ->required();
  cmd->add_option("--sequences", options->sequences,
                  "Comma-separated sequences of DATASET, e.g. 00,01 (default: all)");
  cmd->add_option("--min-instance-points", c.min_instance_points,
                  "small_instance: instances with fewer points are reported")
      ->capture_default_str();
  cmd->add_option("--split-distance", c.split_distance,
                  "instance_split: metres between pieces of one instance that make it split")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--isolation-radius", c.isolation_radius,
                  "isolated_points: radius in metres; a labelled point is isolated when all its "
                  "neighbours there (at least --isolation-min-neighbours) carry another label")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--isolation-min-neighbours", c.isolation_min_neighbours,
                  "isolated_points: points with fewer neighbours are not judged")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-unlabelled-share", c.max_unlabelled_share,
                  "unlabelled_share: reported above this share (0..1) of unlabelled points")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--flicker-voxel", c.flicker_voxel,
                  "class_flicker: world voxel edge in metres; a voxel flickers when both "
                  "consecutive scans have --flicker-min-points static points there, each scan all "
                  "of one class, and the classes differ")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--flicker-min-points", c.flicker_min_points,
                  "class_flicker: static points each scan needs in a voxel")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  addSchemaOption(cmd, options->schema_path);
  cmd->add_flag("--json", options->json,
                "Print one JSON object: counts per kind and `problems`, each with scan, kind, "
                "points (a count), instance, class (raw id), point_indices");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addCheckCommand);

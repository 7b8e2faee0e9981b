// `lps simulate`: synthetic HDL-64E sequences with panoptic ground truth in SemanticKITTI layout.

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "model/colouring/PointColouring.h"
#include "model/io/AtomicFile.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/simulation/ScanPreviewRenderer.h"
#include "model/simulation/SequenceSimulator.h"
#include "model/simulation/StreetKindMix.h"

namespace lps::cli {
namespace {

struct SimulateOptions {
  std::string out;
  std::string sequences = "00";
  int scans = 50;
  uint64_t seed = 1;
  int threads = 1;
  double ego_speed = 8.0;
  double yaw_rate = 0.0;
  bool motion_correction = false;
  std::string street = "any";
  bool json = false;
  std::string schema_path;
  std::string preview_path;
};

// 3D view of the first scan, points coloured by class.
Status writePreview(const SequenceSimulator& simulator, const LabelSchema& schema,
                    const std::string& path) {
  const SimulatedScan first = simulator.simulateScan(0);
  auto png = renderScanPreviewPng(first.scan, semanticColours(first.labels, schema));
  if (!png) return png.error();
  return writeFileAtomically(path, png->data(), png->size());
}

int runSimulate(const SimulateOptions& o) {
  const std::vector<std::string> sequences = parseSequenceList(o.sequences);
  if (sequences.empty()) return fail(badInput("--sequences: no sequence given"));
  std::vector<int> numbers;
  for (const auto& name : sequences) {
    try {
      std::size_t used = 0;
      numbers.push_back(std::stoi(name, &used));
      if (used != name.size() || numbers.back() < 0) throw std::invalid_argument(name);
    } catch (const std::exception&) {
      return fail(badInput("--sequences: '" + name + "' is not a sequence number"));
    }
  }
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  const std::map<std::string, StreetKind> kinds = {{"any", StreetKind::kAny},
                                                   {"residential", StreetKind::kResidential},
                                                   {"avenue", StreetKind::kAvenue},
                                                   {"country", StreetKind::kCountryRoad}};
  const auto kind = kinds.find(o.street);
  if (kind == kinds.end()) {
    return fail(
        badInput("--street: '" + o.street + "' is not one of any, residential, avenue, country"));
  }
  // Several sequences of any kind hold the kinds in KITTI's proportions (StreetKindMix).
  const std::vector<StreetKind> street_kinds =
      kind->second == StreetKind::kAny && sequences.size() > 1
          ? stratifiedStreetKinds(sequences.size(), o.seed)
          : std::vector<StreetKind>(sequences.size(), kind->second);
  const SequenceSimulationOptions options = SequenceSimulationOptions()
                                                .setScans(o.scans)
                                                .setSeed(o.seed)
                                                .egoSpeed(o.ego_speed)
                                                .egoYawRate(o.yaw_rate)
                                                .motionCorrection(o.motion_correction);
  const auto start = std::chrono::steady_clock::now();
  SequenceWriteStats total;
  const auto kind_name = [&kinds](StreetKind k) {
    for (const auto& [name, value] : kinds) {
      if (value == k) return name;
    }
    return std::string("any");
  };
  nlohmann::json street_of_sequence = nlohmann::json::object();
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    SequenceSimulationOptions sequence_options = options;
    sequence_options.scene.streetKind(street_kinds[i]);
    const SequenceSimulator simulator(sequence_options, numbers[i]);
    const std::string folder = o.out + "/sequences/" + sequences[i];
    auto stats = writeSimulatedSequence(simulator, folder, o.threads);
    if (!stats) return fail(stats.error());
    if (i == 0 && !o.preview_path.empty()) {
      const Status written = writePreview(simulator, *schema, o.preview_path);
      if (!written) return fail(written.error());
    }
    street_of_sequence[sequences[i]] = kind_name(street_kinds[i]);
    total.scans += stats->scans;
    total.points += stats->points;
    for (const auto& [id, count] : stats->semantic_counts) total.semantic_counts[id] += count;
    if (!o.json) {
      std::cout << folder << ": " << stats->scans << " scans, " << stats->points << " points ("
                << kind_name(street_kinds[i]) << ")\n";
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    nlohmann::json j;
    j["scans"] = total.scans;
    j["points"] = total.points;
    j["seconds"] = seconds;
    j["sequences"] = sequences;
    j["streets"] = street_of_sequence;  // "any": drawn by the sequence's own seed
    j["classes"] = nlohmann::json::object();
    for (const auto& [id, count] : total.semantic_counts) j["classes"][schema->rawName(id)] = count;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << total.scans << " scans, " << total.points << " points in " << seconds << " s\n";
  }
  return kSuccess;
}

}  // namespace

void addSimulateCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<SimulateOptions>(
      app, run, "simulate",
      "Write synthetic HDL-64E sequences with panoptic labels (SemanticKITTI layout)", runSimulate);
  cmd->add_option("--out", options->out, "Dataset folder (gets sequences/NN/...)")->required();
  cmd->add_option("--sequences", options->sequences, "Sequence numbers, e.g. 00,01");
  cmd->add_option("--scans", options->scans, "Scans per sequence")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", options->seed, "Random seed (same seed, same bytes)");
  cmd->add_option("--threads", options->threads, "Scans simulated in parallel")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--ego-speed", options->ego_speed, "Ego speed in m/s")
      ->check(CLI::Range(0.0, 40.0));
  cmd->add_option("--yaw-rate", options->yaw_rate, "Ego yaw rate in rad/s")
      ->check(CLI::Range(-1.0, 1.0));
  cmd->add_flag("--motion-correction", options->motion_correction,
                "Express every point in the mid-sweep frame (default: each in the frame of its "
                "own firing, as real KITTI files are)");
  cmd->add_option("--street", options->street,
                  "Street kind: any (KITTI's mix, stratified over the sequences), residential, "
                  "avenue, country");
  addSchemaOption(cmd, options->schema_path);
  cmd->add_flag("--json", options->json, "Print one JSON object");
  cmd->add_option("--preview", options->preview_path,
                  "Also write a 3D view of the first scan (PNG, coloured by class)");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addSimulateCommand);

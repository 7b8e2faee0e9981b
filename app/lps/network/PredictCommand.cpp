// `lps predict`: run a model over a SemanticKITTI-layout dataset and write the benchmark layout
// PREDDIR/sequences/NN/predictions/NNNNNN.label that `lps eval` reads.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numeric>

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "inference/Predictor.h"
#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "model/io/SemanticKittiDataset.h"

namespace lps::cli {
namespace {

struct PredictOptions {
  std::string model;
  std::string dataset;
  std::string sequences;
  std::string out;
  std::string schema_path;
  int threads = 1;
  bool json = false;
};

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Per point: float32 semantic softmax max, then float32 kNN vote share (8 bytes per point).
Status writeConfidenceFile(const std::string& path, const inference::Prediction& p) {
  std::vector<float> values;
  values.reserve(2 * p.confidence.size());
  for (std::size_t i = 0; i < p.confidence.size(); ++i) {
    values.push_back(p.confidence[i]);
    values.push_back(p.vote_share[i]);
  }
  return writeFileAtomically(path, values.data(), values.size() * sizeof(float));
}

Status ensureFolder(const std::string& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return badInput("cannot create folder " + folder + ": " + ec.message());
  return Status::ok();
}

int runPredict(const PredictOptions& o) {
  if (o.threads < 1) return fail(badInput("--threads must be at least 1"));
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  auto predictor = inference::Predictor::load(o.model, *schema,
                                              inference::PredictorOptions().setThreads(o.threads));
  if (!predictor) return fail(predictor.error());
  auto dataset = SemanticKittiDataset::open(
      o.dataset, o.sequences.empty() ? std::vector<std::string>{} : parseSequenceList(o.sequences));
  if (!dataset) return fail(dataset.error());

  const std::vector<ScanEntry> scans = dataset->allScans();
  std::vector<double> per_scan, projection, network, fusion, backprojection;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const ScanEntry& entry = scans[i];
    auto scan = SemanticKittiDataset::loadScan(entry);
    if (!scan) return fail(scan.error());
    const auto start = std::chrono::steady_clock::now();
    auto prediction = predictor->predict(*scan);
    if (!prediction) return fail(prediction.error());
    per_scan.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    const auto& t = prediction->timings;
    projection.push_back(t.projection_ms);
    network.push_back(t.network_ms);
    fusion.push_back(t.fusion_ms);
    backprojection.push_back(t.backprojection_ms);

    const std::string sequence_dir = o.out + "/sequences/" + entry.sequence;
    for (const char* sub : {"/predictions", "/confidence"}) {
      if (Status s = ensureFolder(sequence_dir + sub); !s) return fail(s.error());
    }
    if (Status s = writeLabelFile(sequence_dir + "/predictions/" + entry.frame + ".label",
                                  prediction->labels);
        !s) {
      return fail(s.error());
    }
    if (Status s =
            writeConfidenceFile(sequence_dir + "/confidence/" + entry.frame + ".bin", *prediction);
        !s) {
      return fail(s.error());
    }
    std::cerr << "lps: predict " << entry.sequence << "/" << entry.frame << " (" << i + 1 << "/"
              << scans.size() << ") " << static_cast<int>(per_scan.back()) << " ms, "
              << prediction->instances.size() << " instances\n";
  }

  if (o.json) {
    nlohmann::json j;
    j["scans"] = scans.size();
    j["ms_per_scan_mean"] = mean(per_scan);
    j["ms_per_scan_median"] = median(per_scan);
    j["ms_projection"] = mean(projection);
    j["ms_network"] = mean(network);
    j["ms_fusion"] = mean(fusion);
    j["ms_backprojection"] = mean(backprojection);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "scans               " << scans.size() << "\n"
              << "ms per scan         " << mean(per_scan) << " mean, " << median(per_scan)
              << " median\n"
              << "stages (mean ms)    projection " << mean(projection) << ", network "
              << mean(network) << ", fusion " << mean(fusion) << ", back-projection "
              << mean(backprojection) << "\n"
              << "predictions in      " << o.out << "/sequences/NN/predictions\n";
  }
  return kSuccess;
}

}  // namespace

void addPredictCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<PredictOptions>();
  CLI::App* cmd = app.add_subcommand("predict", "Panoptic predictions of a model over a dataset");
  cmd->add_option("--model", o->model, "Weights file (.h5)")->required();
  cmd->add_option("--dataset", o->dataset, "DATASET (with sequences/) or one sequence folder")
      ->required();
  cmd->add_option("--sequences", o->sequences,
                  "Comma-separated sequences, e.g. 00,08 (default: all)");
  cmd->add_option("--out", o->out, "Output folder PREDDIR")->required();
  cmd->add_option("--threads", o->threads, "CPU threads for the network (default 1)");
  cmd->add_option("--schema", o->schema_path, "Label schema YAML (default: SemanticKITTI)");
  cmd->add_flag("--json", o->json, "Print timings as one JSON object");
  cmd->callback([o, &run] { run = [o] { return runPredict(*o); }; });
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addPredictCommand);

// `lps predict`: run a model over a SemanticKITTI-layout dataset and write the benchmark layout
// PREDDIR/sequences/NN/predictions/NNNNNN.label that `lps eval` reads.
// Batch use: --shard K/N (or the MPI rank under mpirun) does only part of the sorted scan list;
// scans whose outputs are already complete are skipped unless --force; rank 0 gathers every
// rank's per-scan timings for the summary. Within a process, --threads N keeps N scans in flight
// (reading, network and post-processing of one overlap with the others'), written in list order.

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/lps/BatchMemory.h"
#include "app/lps/BatchSharding.h"
#include "app/lps/CliSupport.h"
#include "app/lps/ProcessGroup.h"
#include "app/lps/Subcommands.h"
#include "inference/Predictor.h"
#include "inference/TorchThreads.h"
#include "model/io/LabelFile.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/jobs/OrderedPipeline.h"
#include "model/jobs/OutputCompleteness.h"
#include "model/jobs/ScanTimings.h"
#include "model/prelabel/PredictionConfidenceFile.h"

namespace lps::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct PredictOptions {
  std::string model;
  std::string dataset;
  std::string sequences;
  std::string out;
  std::string schema_path;
  int threads = 1;
  int scans_in_flight = 0;  // 0: as splitPredictionThreads decides
  bool json = false;
  BatchShardOptions batch;
};

Status ensureFolder(const std::string& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return badInput("cannot create folder " + folder + ": " + ec.message());
  return Status::ok();
}

struct ScanOutputs {
  std::string labels, confidence;
};

ScanOutputs outputsOf(const PredictOptions& o, const ScanEntry& entry) {
  const std::string sequence_dir = o.out + "/sequences/" + entry.sequence;
  return {sequence_dir + "/predictions/" + entry.frame + ".label",
          sequence_dir + "/confidence/" + entry.frame + ".bin"};
}

// Both files there with the sizes the scan's point count gives: an earlier run finished it. The
// count comes from the scan's file size where the format allows, so a resumed job reads no scan
// it skips.
bool outputsComplete(const PredictOptions& o, const ScanEntry& entry) {
  auto points = scanPointCountFromSize(entry.scan_path);
  if (!points) {
    auto scan = SemanticKittiDataset::loadScan(entry);
    if (!scan) return false;  // predicting it reports the error
    points = scan->size();
  }
  const ScanOutputs files = outputsOf(o, entry);
  return labelFileComplete(files.labels, *points) &&
         fileHasSize(files.confidence, kPredictionConfidenceBytesPerPoint * *points);
}

// What one rank did; rank 0 gathers these.
struct PredictShardReport {
  std::size_t skipped = 0;
  std::vector<ScanTiming> timings;  // scans predicted in this run
};

// One scan's prediction on its way from a worker to the writer.
struct PredictedScan {
  inference::Prediction prediction;
  ScanTiming timing;
};

Status writePrediction(const PredictOptions& o, const ScanEntry& entry,
                       const inference::Prediction& prediction) {
  const std::string sequence_dir = o.out + "/sequences/" + entry.sequence;
  for (const char* sub : {"/predictions", "/confidence"}) {
    if (Status s = ensureFolder(sequence_dir + sub); !s) return s;
  }
  const ScanOutputs files = outputsOf(o, entry);
  if (Status s = writePredictionConfidenceFile(files.confidence, prediction.confidence,
                                               prediction.vote_share);
      !s)
    return s;
  return writeLabelFile(files.labels, prediction.labels);
}

// Reading and prediction run on `scans_in_flight` workers; writing and the log lines follow in
// list order on this thread, so the files and the log are those of a plain loop.
Status predictShard(const PredictOptions& o, const inference::Predictor& predictor,
                    const std::vector<ScanEntry>& scans, const ShardSpec& shard,
                    const std::string& prefix, int scans_in_flight, PredictShardReport& report) {
  const std::vector<std::size_t> positions = shardPositions(scans.size(), shard);
  std::vector<std::size_t> todo;  // into positions
  for (std::size_t k = 0; k < positions.size(); ++k) {
    if (!o.batch.force && outputsComplete(o, scans[positions[k]])) {
      ++report.skipped;
    } else {
      todo.push_back(k);
    }
  }
  const auto produce = [&](std::size_t t) -> Result<PredictedScan> {
    const ScanEntry& entry = scans[positions[todo[t]]];
    auto scan = SemanticKittiDataset::loadScan(entry);
    if (!scan) return scan.error();
    const auto start = Clock::now();
    auto prediction = predictor.predict(*scan);
    if (!prediction) return prediction.error();
    const auto& st = prediction->timings;
    const ScanTiming timing{std::chrono::duration<double, std::milli>(Clock::now() - start).count(),
                            st.projection_ms, st.network_ms, st.fusion_ms, st.backprojection_ms};
    return PredictedScan{std::move(*prediction), timing};
  };
  const auto consume = [&](std::size_t t, PredictedScan&& done) -> Status {
    const ScanEntry& entry = scans[positions[todo[t]]];
    if (Status s = writePrediction(o, entry, done.prediction); !s) return s;
    report.timings.push_back(done.timing);
    std::cerr << "lps: " << prefix << "predict " << entry.sequence << "/" << entry.frame << " ("
              << todo[t] + 1 << "/" << positions.size() << ") "
              << static_cast<int>(done.timing.total_ms) << " ms, "
              << done.prediction.instances.size() << " instances\n";
    return Status::ok();
  };
  auto end = runOrderedPipeline<PredictedScan>(
      todo.size(), produce, consume, OrderedPipelineOptions().setWorkers(scans_in_flight));
  return end.status();
}

std::string encodeShardReport(const Status& status, const PredictShardReport& report) {
  return encodeRankReport({status ? "" : status.message(), std::to_string(report.skipped) + "\n" +
                                                               serialiseTimings(report.timings)});
}

// Adds one rank's report body (skipped count, then its timings) to `into`.
Status addShardReport(const std::string& who, const std::string& body, PredictShardReport& into) {
  const std::size_t newline = body.find('\n');
  if (newline == std::string::npos) return internalError(who + ": malformed timing report");
  into.skipped += std::stoull(body.substr(0, newline));
  auto timings = parseTimings(body.substr(newline + 1));
  if (!timings) return internalError(who + ": " + timings.message());
  into.timings.insert(into.timings.end(), timings->begin(), timings->end());
  return Status::ok();
}

// What this process spent: its thread split and CPU seconds (every thread, user and system).
struct RunResources {
  inference::PredictionThreads threads;
  double cpu_seconds = 0;
};

double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

void printSummary(const PredictOptions& o, std::size_t scans_in_list, const ShardSpec& shard,
                  int ranks, const PredictShardReport& all, double wall_seconds,
                  const RunResources& resources) {
  const TimingSummary t = summariseTimings(all.timings);
  const double per_second = wall_seconds > 0 ? t.scans / wall_seconds : 0.0;
  if (o.json) {
    nlohmann::json j;
    j["scans"] = t.scans;
    j["scans_in_list"] = scans_in_list;
    j["scans_skipped"] = all.skipped;
    j["shard"] = ranks > 1 ? "all ranks" : shard.text();
    j["ranks"] = ranks;
    j["wall_seconds"] = wall_seconds;
    j["scans_per_second"] = per_second;
    j["ms_per_scan_mean"] = t.total_mean_ms;
    j["ms_per_scan_median"] = t.total_median_ms;
    j["ms_projection"] = t.projection_mean_ms;
    j["ms_network"] = t.network_mean_ms;
    j["ms_fusion"] = t.fusion_mean_ms;
    j["ms_backprojection"] = t.backprojection_mean_ms;
    j["threads"] = o.threads;
    j["scans_in_flight"] = resources.threads.scans_in_flight;
    j["intra_op_threads"] = resources.threads.intra_op;
    if (ranks == 1) {  // the CPU time of this process only
      j["cpu_seconds"] = resources.cpu_seconds;
      j["cpu_ms_per_scan"] = t.scans > 0 ? 1000.0 * resources.cpu_seconds / t.scans : 0.0;
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "scans               " << t.scans << " predicted, " << all.skipped
              << " already complete, of " << scans_in_list << " in the list";
    if (!shard.isWhole() && ranks == 1) std::cout << " (shard " << shard.text() << ")";
    std::cout << "\n"
              << "throughput          " << per_second << " scans/s over " << wall_seconds << " s, "
              << ranks << (ranks == 1 ? " process" : " ranks") << "\n"
              << "ms per scan         " << t.total_mean_ms << " mean, " << t.total_median_ms
              << " median\n"
              << "stages (mean ms)    projection " << t.projection_mean_ms << ", network "
              << t.network_mean_ms << ", fusion " << t.fusion_mean_ms << ", back-projection "
              << t.backprojection_mean_ms << "\n"
              << "threads             " << resources.threads.scans_in_flight
              << " scans in flight x " << resources.threads.intra_op << " intra-op\n";
    if (ranks == 1 && t.scans > 0) {
      std::cout << "CPU time            " << 1000.0 * resources.cpu_seconds / t.scans
                << " ms per scan (" << resources.cpu_seconds << " s in all)\n";
    }
    std::cout << "predictions in      " << o.out << "/sequences/NN/predictions\n";
  }
}

int runPredict(const PredictOptions& o) {
  keepFreedMemoryForReuse();
  ProcessGroup group;
  // Every rank reaches the barrier and the gather, errors included, so none waits forever.
  Status status = Status::ok();
  auto shard = o.batch.resolve(group);
  if (!shard) status = shard.error();
  if (status && o.threads < 1) status = badInput("--threads must be at least 1");
  auto schema = loadSchema(o.schema_path);
  if (status && !schema) status = schema.error();
  std::vector<ScanEntry> scans;
  if (status) {
    auto dataset =
        SemanticKittiDataset::open(o.dataset, o.sequences.empty() ? std::vector<std::string>{}
                                                                  : parseSequenceList(o.sequences));
    if (dataset) {
      scans = dataset->allScans();  // sequence, then frame order: the same list on every rank
    } else {
      status = dataset.error();
    }
  }
  RunResources resources;
  if (status && shard) {
    resources.threads = inference::splitPredictionThreads(
        o.threads, shardPositions(scans.size(), *shard).size(), o.scans_in_flight);
  }
  std::optional<inference::Predictor> predictor;
  if (status) {
    auto loaded = inference::Predictor::load(
        o.model, *schema, inference::PredictorOptions().setThreads(resources.threads.intra_op));
    if (loaded) {
      predictor.emplace(std::move(*loaded));
    } else {
      status = loaded.error();
    }
  }

  group.barrier();  // the throughput clock starts when every rank has its model
  const auto start = Clock::now();
  const double cpu_start = processCpuSeconds();
  PredictShardReport mine;
  if (status) {
    status = predictShard(o, *predictor, scans, *shard, rankPrefix(group),
                          resources.threads.scans_in_flight, mine);
  }
  resources.cpu_seconds = processCpuSeconds() - cpu_start;
  if (!group.communicates()) {
    // Ranks from the environment without MPI: each reports its own part.
    if (!status) return fail(status.error());
    printSummary(o, scans.size(), *shard, 1, mine,
                 std::chrono::duration<double>(Clock::now() - start).count(), resources);
    return kSuccess;
  }
  const std::vector<std::string> reports = group.gatherOnRoot(encodeShardReport(status, mine));
  const double wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  // Rank 0 reports every rank's error; the others only exit with theirs.
  if (!group.isRoot()) return status ? kSuccess : exitCode(status.error());

  PredictShardReport all;
  const Status combined =
      combineRankReports(reports, [&](const std::string& who, const std::string& body) {
        return addShardReport(who, body, all);
      });
  if (!combined) return fail(combined.error());
  printSummary(o, scans.size(), *shard, group.size(), all, wall_seconds, resources);
  return kSuccess;
}

}  // namespace

void addPredictCommand(CLI::App& app, Runner& run) {
  const auto [cmd, o] = addSubcommand<PredictOptions>(
      app, run, "predict", "Panoptic predictions of a model over a dataset", runPredict);
  cmd->add_option("--model", o->model, "Weights file (.h5)")->required();
  cmd->add_option("--dataset", o->dataset, "DATASET (with sequences/) or one sequence folder")
      ->required();
  cmd->add_option("--sequences", o->sequences,
                  "Comma-separated sequences, e.g. 00,08 (default: all)");
  cmd->add_option("--out", o->out, "Output folder PREDDIR")->required();
  cmd->add_option("--threads", o->threads,
                  "CPU threads (default 1); by default one scan in flight per thread");
  cmd->add_option("--scans-in-flight", o->scans_in_flight,
                  "Scans predicted at once (default: --threads); the threads left over go to "
                  "each operator");
  addSchemaOption(cmd, o->schema_path);
  cmd->add_flag("--json", o->json, "Print timings as one JSON object");
  o->batch.addOptions(*cmd, /*resumable=*/true);
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addPredictCommand);

// `lps eval`: panoptic quality of predictions against ground truth, the SemanticKITTI
// benchmark's figures (evaluate_panoptic.py), plus per-scan ranking and border IoU.
// Batch use: --shard K/N evaluates part of the sorted scan list and --tallies-out keeps its
// tallies; `lps eval --merge-tallies a b ...` combines the parts. Under mpirun, rank 0 gathers
// the ranks' tallies. Either way the figures equal a single process's exactly.

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "app/lps/BatchSharding.h"
#include "app/lps/CliSupport.h"
#include "app/lps/ProcessGroup.h"
#include "app/lps/Subcommands.h"
#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/jobs/PanopticTallyFile.h"
#include "model/metrics/BenchmarkLayout.h"
#include "model/metrics/BorderIoU.h"
#include "model/metrics/DatasetEvaluation.h"
#include "model/metrics/PanopticEvaluator.h"
#include "model/metrics/ScanScores.h"

namespace lps::cli {
namespace {

struct EvalOptions {
  std::string dataset;
  std::string predictions;
  std::string sequences;
  std::string schema_path;
  int min_points = PanopticEvaluatorOptions().min_points;
  bool json = false;
  std::string per_scan_csv;
  int threads = 1;
  bool border_iou = false;
  BatchShardOptions batch;
  std::string tallies_out;
  std::vector<std::string> merge_tallies;
};

std::string percent(double fraction) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << std::setw(6) << 100.0 * fraction;
  return s.str();
}

nlohmann::json toJson(const PanopticScores& s, const BorderIoUScores* border) {
  nlohmann::json j;
  j["pq_mean"] = s.pq;
  j["pq_dagger"] = s.pq_dagger;
  j["sq_mean"] = s.sq;
  j["rq_mean"] = s.rq;
  j["iou_mean"] = s.miou;
  j["pq_things"] = s.pq_things;
  j["sq_things"] = s.sq_things;
  j["rq_things"] = s.rq_things;
  j["pq_stuff"] = s.pq_stuff;
  j["sq_stuff"] = s.sq_stuff;
  j["rq_stuff"] = s.rq_stuff;
  j["classes"] = nlohmann::json::object();
  for (const ClassScores& c : s.classes) {
    j["classes"][c.name] = {{"pq", c.pq}, {"sq", c.sq}, {"rq", c.rq}, {"iou", c.iou},
                            {"tp", c.tp}, {"fp", c.fp}, {"fn", c.fn}};
  }
  j["scans"] = s.scans;
  if (border) {
    j["border_iou"] = nlohmann::json::object();
    j["border_iou"]["mean"] = border->mean_iou;
    for (const BorderClassIoU& c : border->classes) j["border_iou"][c.name] = c.iou;
  }
  return j;
}

void printTable(const PanopticScores& s, const BorderIoUScores* border) {
  std::cout << "class              PQ     SQ     RQ    IoU      TP      FP      FN"
            << (border ? "  border IoU" : "") << "\n";
  for (const ClassScores& c : s.classes) {
    std::cout << std::left << std::setw(15) << c.name << std::right << percent(c.pq) << " "
              << percent(c.sq) << " " << percent(c.rq) << " " << percent(c.iou) << " "
              << std::setw(7) << c.tp << " " << std::setw(7) << c.fp << " " << std::setw(7) << c.fn;
    if (border && c.thing) {
      for (const BorderClassIoU& b : border->classes) {
        if (b.learning_id == c.learning_id) std::cout << "      " << percent(b.iou);
      }
    }
    // The benchmark's means count such classes as 0; say why the row is 0.
    if (!c.present) std::cout << "  (absent)";
    std::cout << "\n";
  }
  std::cout << "\nscans " << s.scans << " (figures in percent)\n"
            << "PQ      " << percent(s.pq) << "   PQ-dagger " << percent(s.pq_dagger) << "\n"
            << "SQ      " << percent(s.sq) << "   RQ        " << percent(s.rq) << "\n"
            << "PQ th   " << percent(s.pq_things) << "   SQ th     " << percent(s.sq_things)
            << "   RQ th " << percent(s.rq_things) << "\n"
            << "PQ st   " << percent(s.pq_stuff) << "   SQ st     " << percent(s.sq_stuff)
            << "   RQ st " << percent(s.rq_stuff) << "\n"
            << "mIoU    " << percent(s.miou) << "\n";
  if (border) std::cout << "border IoU (things) " << percent(border->mean_iou) << "\n";
}

Status writePerScanCsv(const std::string& path, const std::vector<EvaluationPair>& pairs,
                       const std::vector<ScanScore>& scores) {
  std::ostringstream csv;
  csv << "sequence,frame,pq,miou,pq_things,pq_stuff,worst_class,worst_class_pq\n";
  csv << std::setprecision(17);
  for (std::size_t i : rankWorstFirst(scores)) {
    const ScanScore& s = scores[i];
    csv << pairs[i].sequence << "," << pairs[i].frame << "," << s.pq << "," << s.miou << ","
        << s.pq_things << "," << s.pq_stuff << "," << s.worst_class_name << "," << s.worst_class_pq
        << "\n";
  }
  const std::string text = csv.str();
  return writeFileAtomically(path, text.data(), text.size());
}

void warnUnknownIds(const std::map<uint32_t, int64_t>& ids, const std::string& where) {
  for (const auto& [id, points] : ids) {
    warn(where + ": " + std::to_string(points) + " points with raw id " + std::to_string(id) +
         " that the schema's learning_map does not know; evaluated as class 0 as the "
         "benchmark does");
  }
}

// Figures, warnings, per-scan CSV and border IoU of a finished evaluation.
int report(const EvalOptions& o, const LabelSchema& schema, const PanopticTallies& tallies,
           const BorderIoUScores* border, const std::vector<EvaluationPair>* pairs,
           const std::vector<ScanScore>* scan_scores) {
  if (!o.tallies_out.empty()) {
    const std::string text = serialisePanopticTallies(tallies);
    const Status written = writeFileAtomically(o.tallies_out, text.data(), text.size());
    if (!written) return fail(written.error());
  }
  if (!tallies.complete()) {
    warn("figures of part of the evaluation only (" + std::to_string(tallies.counts.scans) +
         " of " + std::to_string(tallies.evaluation_scans) +
         " scans); combine every shard's --tallies-out with `lps eval --merge-tallies`");
  }
  warnUnknownIds(tallies.counts.unknown_gt_ids, "ground truth");
  warnUnknownIds(tallies.counts.unknown_pred_ids, "predictions");
  const PanopticScores scores = panopticScores(tallies.counts, schema);
  if (!o.per_scan_csv.empty() && pairs && scan_scores) {
    const Status written = writePerScanCsv(o.per_scan_csv, *pairs, *scan_scores);
    if (!written) return fail(written.error());
  }
  if (o.json) {
    std::cout << toJson(scores, border).dump(2) << "\n";
  } else {
    printTable(scores, border);
  }
  return kSuccess;
}

// `lps eval --merge-tallies a b ...`: the figures of shards evaluated separately.
int runMergeTallies(const EvalOptions& o) {
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  std::optional<PanopticTallies> whole;
  for (const std::string& path : o.merge_tallies) {
    auto text = readWholeFile(path);
    if (!text) return fail(text.error());
    auto part = parsePanopticTallies(*text, path);
    if (!part) return fail(part.error());
    if (!whole) {
      if (part->schema_name != schema->name() ||
          part->counts.num_classes != schema->numLearningClasses()) {
        return fail(badInput(path + ": tallies of schema '" + part->schema_name + "' (" +
                             std::to_string(part->counts.num_classes) +
                             " classes), but the schema given is '" + schema->name() +
                             "'; pass the same --schema as the evaluation"));
      }
      whole = std::move(*part);
    } else if (Status s = mergePanopticTallies(*whole, *part, path); !s) {
      return fail(s.error());
    }
  }
  if (!whole->complete()) {
    return fail(badInput("the tallies hold " + std::to_string(whole->counts.scan_iou_sums.size()) +
                         " of the " + std::to_string(whole->evaluation_scans) +
                         " scans of the evaluation: a shard is missing"));
  }
  return report(o, *schema, *whole, nullptr, nullptr, nullptr);
}

// This process's part of the evaluation (all of it without sharding).
struct ShardEvaluation {
  std::optional<PanopticTallies> tallies;
  std::vector<ScanScore> scan_scores;
  std::optional<BorderIoUScores> border;
};

Result<ShardEvaluation> evaluateShard(const EvalOptions& o, const LabelSchema& schema,
                                      const std::vector<EvaluationPair>& pairs,
                                      const ShardSpec& shard) {
  auto evaluated = evaluateDatasetScans(pairs, shardPositions(pairs.size(), shard), schema,
                                        DatasetEvaluationOptions()
                                            .minPoints(o.min_points)
                                            .threadCount(o.threads)
                                            .borderIoU(o.border_iou, o.dataset));
  if (!evaluated) return evaluated.error();
  ShardEvaluation result;
  result.tallies = PanopticTallies{schema.name(), o.min_points, static_cast<int64_t>(pairs.size()),
                                   std::move(evaluated->counts)};
  result.scan_scores = std::move(evaluated->scan_scores);
  result.border = std::move(evaluated->border);
  return result;
}

int runEval(const EvalOptions& o) {
  if (!o.merge_tallies.empty()) return runMergeTallies(o);
  ProcessGroup group;
  // Every rank reaches the gather, errors included, so none waits forever.
  Status status = Status::ok();
  auto shard = o.batch.resolveGathered(group, "`lps eval --merge-tallies`");
  if (!shard) status = shard.error();
  if (status && (o.dataset.empty() || o.predictions.empty())) {
    status = badInput("--dataset and --predictions are required (or --merge-tallies)");
  }
  if (status && o.min_points < 1) status = badInput("--min-points must be at least 1");
  if (status && !shard->isWhole() && (o.border_iou || !o.per_scan_csv.empty())) {
    status = badInput(
        "--border-iou and --per-scan need the whole evaluation in one process "
        "(not with --shard or several MPI ranks)");
  }
  auto schema = loadSchema(o.schema_path);
  if (status && !schema) status = schema.error();
  std::vector<EvaluationPair> pairs;
  if (status) {
    auto paired = pairBenchmarkFiles(o.dataset, o.predictions, parseSequenceList(o.sequences));
    if (paired) {
      pairs = std::move(*paired);
    } else {
      status = paired.error();
    }
  }
  ShardEvaluation mine;
  if (status) {
    auto evaluated = evaluateShard(o, *schema, pairs, *shard);
    if (evaluated) {
      mine = std::move(*evaluated);
    } else {
      status = evaluated.error();
    }
  }
  if (group.size() == 1) {
    if (!status) return fail(status.error());
    return report(o, *schema, *mine.tallies, mine.border ? &*mine.border : nullptr, &pairs,
                  &mine.scan_scores);
  }

  const std::string body = status ? serialisePanopticTallies(*mine.tallies) : "";
  const std::vector<std::string> reports =
      group.gatherOnRoot(encodeRankReport({status ? "" : status.message(), body}));
  // Rank 0 reports every rank's error; the others only exit with theirs.
  if (!group.isRoot()) return status ? kSuccess : exitCode(status.error());
  std::optional<PanopticTallies> whole;
  const Status combined =
      combineRankReports(reports, [&](const std::string& who, const std::string& body) -> Status {
        auto part = parsePanopticTallies(body, who);
        if (!part) return internalError(part.message());
        if (!whole) {
          whole = std::move(*part);
          return Status::ok();
        }
        return mergePanopticTallies(*whole, *part, who);
      });
  if (!combined) return fail(combined.error());
  return report(o, *schema, *whole, nullptr, nullptr, nullptr);
}

}  // namespace

void addEvalCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<EvalOptions>(
      app, run, "eval",
      "Panoptic quality of predictions against ground truth (SemanticKITTI benchmark)", runEval);
  cmd->add_option("--dataset", options->dataset,
                  "DATASET with sequences/NN/labels/*.label (required unless --merge-tallies)");
  cmd->add_option("--predictions", options->predictions,
                  "PREDICTIONS with sequences/NN/predictions/*.label (required unless "
                  "--merge-tallies)");
  cmd->add_option("--sequences", options->sequences,
                  "Comma-separated sequences, e.g. 08 (default: all with labels/)");
  addSchemaOption(cmd, options->schema_path);
  cmd->add_option("--min-points", options->min_points,
                  "Smallest unmatched segment counted as FP/FN (50 SemanticKITTI, 15 nuScenes)");
  cmd->add_flag("--json", options->json, "Print one JSON object (fractions 0..1)");
  cmd->add_option("--per-scan", options->per_scan_csv, "Write per-scan scores, worst first (CSV)");
  cmd->add_option("--threads", options->threads, "Scans evaluated in parallel")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--border-iou", options->border_iou,
                "Also IoU within 2 px of instance borders (reads DATASET velodyne scans)");
  options->batch.addOptions(*cmd, /*resumable=*/false);
  cmd->add_option("--tallies-out", options->tallies_out,
                  "Write the evaluation tallies (of this shard, or merged on rank 0) to FILE");
  cmd->add_option("--merge-tallies", options->merge_tallies,
                  "Figures of --tallies-out files of every shard, combined exactly")
      ->expected(1, -1);
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addEvalCommand);

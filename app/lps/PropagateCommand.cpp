// `lps propagate`: carry one scan's labels to other scans of its sequence (model/assist/
// LabelCarryOver.h), registered by the sequence's poses or, with --no-poses or without
// poses.txt, by point-to-plane ICP (ScanIcp.h); scored against the targets' labels where they
// exist, with the ICP pose error where the poses exist to compare with.

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/lps/AssistInput.h"
#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "model/assist/CarryOverScore.h"
#include "model/assist/LabelCarryOver.h"
#include "model/assist/ScanIcp.h"
#include "model/io/LabelFile.h"

namespace lps::cli {
namespace {

struct PropagateOptions {
  std::string dataset;
  std::string from;
  std::string to;
  std::string out;
  std::string schema_path;
  bool no_poses = false;
  bool plain = false;
  bool json = false;
  CarryOverOptions carry;
};

struct ScanRef {
  ScanEntry entry;
  std::size_t index = 0;  // within its sequence
};

Result<ScanRef> findScan(const SemanticKittiDataset& dataset, const std::string& name) {
  const auto slash = name.find('/');
  if (slash == std::string::npos) {
    return badInput("scan '" + name + "' must be SEQUENCE/FRAME, e.g. 00/000001");
  }
  const std::string sequence = name.substr(0, slash), frame = name.substr(slash + 1);
  const SequenceInfo* info = dataset.sequence(sequence);
  if (!info) return badInput("sequence " + sequence + " is not in dataset " + dataset.root());
  for (std::size_t i = 0; i < info->scans.size(); ++i) {
    if (info->scans[i].frame == frame) return ScanRef{info->scans[i], i};
  }
  return badInput(info->folder + " has no scan " + frame);
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Translation (m) and rotation (degrees) of a - b.
std::pair<double, double> poseError(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  const Eigen::Matrix4d d = b.inverse() * a;
  const Eigen::AngleAxisd angle(Eigen::Matrix3d(d.topLeftCorner<3, 3>()));
  return {d.topRightCorner<3, 1>().norm(), std::abs(angle.angle()) * 180.0 / M_PI};
}

int runPropagate(const PropagateOptions& o) {
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  auto dataset = SemanticKittiDataset::open(o.dataset);
  if (!dataset) return fail(dataset.error());
  auto from = findScan(*dataset, o.from);
  if (!from) return fail(from.error());
  if (!from->entry.has_labels) {
    return fail(badInput(from->entry.scan_path + " has no labels to carry (" +
                         from->entry.label_path + ")"));
  }
  auto source = SemanticKittiDataset::loadScan(from->entry);
  if (!source) return fail(source.error());
  auto source_labels = SemanticKittiDataset::loadLabels(from->entry, source->size());
  if (!source_labels) return fail(source_labels.error());
  CarryOverOptions carry = o.carry;
  if (o.plain) carry.plain();

  nlohmann::json targets = nlohmann::json::array();
  for (const std::string& name : parseSequenceList(o.to)) {
    auto to = findScan(*dataset, name);
    if (!to) return fail(to.error());
    if (to->entry.sequence != from->entry.sequence) {
      return fail(badInput("--to " + name + " is not in sequence " + from->entry.sequence +
                           " of --from: labels carry within a sequence"));
    }
    auto target = SemanticKittiDataset::loadScan(to->entry);
    if (!target) return fail(target.error());
    nlohmann::json t = {{"scan", name}, {"points", target->size()}};

    auto in_sequence =
        sourceToTargetInSequence(*dataset, to->entry.sequence, from->index, to->index);
    if (!in_sequence) return fail(in_sequence.error());
    const std::optional<Eigen::Matrix4d> from_poses = *in_sequence;
    Eigen::Matrix4d source_to_target;
    if (from_poses && !o.no_poses) {
      source_to_target = *from_poses;
      t["registration"] = "poses";
    } else {
      const auto start = std::chrono::steady_clock::now();
      const IcpResult icp = registerScans(*source, *target);
      t["registration"] = "icp";
      t["icp_ms"] = 1000 * seconds(start);
      t["icp_iterations"] = icp.iterations;
      t["icp_rms_residual"] = icp.rms_residual;
      source_to_target = icp.source_to_target;
      if (from_poses) {
        const auto [metres, degrees] = poseError(icp.source_to_target, *from_poses);
        t["icp_translation_error_m"] = metres;
        t["icp_rotation_error_deg"] = degrees;
      }
    }
    const auto start = std::chrono::steady_clock::now();
    const CarriedLabels carried =
        carryLabels(*source, *source_labels, *target, source_to_target, carry);
    t["carry_ms"] = 1000 * seconds(start);
    t["carried_points"] = carried.carried_points;
    t["carried_share"] = target->size() ? double(carried.carried_points) / target->size() : 0.0;
    t["moving_points"] = carried.moving_points;
    t["moved_instances"] = carried.moved_instances.size();
    if (to->entry.has_labels) {
      auto truth = SemanticKittiDataset::loadLabels(to->entry, target->size());
      if (!truth) return fail(truth.error());
      auto score = scoreCarryOver(carried.labels, *truth, *schema);
      if (!score) return fail(score.error());
      t["accuracy"] = score->accuracy;
      t["miou"] = score->miou;
      t["miou_static"] = score->miou_static;
      t["class_iou"] = nlohmann::json::object();
      for (const auto& [cls, iou] : score->class_iou) t["class_iou"][cls] = iou;
    }
    if (!o.out.empty()) {
      const std::string path = assistOutputPath(o.out, "labels", to->entry);
      std::error_code ec;
      std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
      const Status written = writeLabelFile(path, carried.labels);
      if (!written) return fail(written.error());
      t["written"] = path;
    }
    targets.push_back(std::move(t));
  }

  if (o.json) {
    const nlohmann::json j = {{"from", o.from},
                              {"max_distance", carry.max_distance},
                              {"range_slope", carry.range_slope},
                              {"skip_moving", carry.skip_moving},
                              {"vote_neighbours", carry.vote_neighbours},
                              {"height_scale", carry.height_scale},
                              {"targets", targets}};
    std::cout << j.dump(2) << "\n";
    return kSuccess;
  }
  for (const nlohmann::json& t : targets) {
    std::cout << o.from << " -> " << t["scan"].get<std::string>() << " ("
              << t["registration"].get<std::string>() << "): " << std::fixed << std::setprecision(1)
              << 100 * t["carried_share"].get<double>() << "% of the points carried";
    if (t.contains("accuracy")) {
      std::cout << ", same label " << 100 * t["accuracy"].get<double>() << "%, mIoU "
                << 100 * t["miou"].get<double>();
    }
    if (t.contains("icp_translation_error_m")) {
      std::cout << std::setprecision(3) << ", ICP vs poses "
                << t["icp_translation_error_m"].get<double>() << " m / "
                << t["icp_rotation_error_deg"].get<double>() << " deg";
    }
    std::cout << "\n";
  }
  return kSuccess;
}

}  // namespace

void addPropagateCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<PropagateOptions>(
      app, run, "propagate",
      "Carry a labelled scan's labels to other scans of its sequence (nearest point after "
      "registration by poses or ICP; moving objects are left out)",
      runPropagate);
  cmd->add_option("--dataset", options->dataset, "DATASET with sequences/NN/ (or one sequence)")
      ->required();
  cmd->add_option("--from", options->from, "Labelled source scan, SEQUENCE/FRAME (00/000000)")
      ->required();
  cmd->add_option("--to", options->to, "Target scans, comma-separated (00/000001,00/000002)")
      ->required();
  cmd->add_flag("--no-poses", options->no_poses,
                "Register by ICP even where the sequence has poses.txt (the pose error is then "
                "reported)");
  cmd->add_option("--out", options->out, "Write OUT/sequences/NN/labels/NNNNNN.label");
  cmd->add_option("--max-distance", options->carry.max_distance,
                  "Farthest a label is carried, metres, near the sensor")
      ->check(CLI::Range(0.01, 10.0));
  cmd->add_option("--range-slope", options->carry.range_slope,
                  "Growth of that distance per metre of range")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--vote-neighbours", options->carry.vote_neighbours,
                  "Source points that vote on a target point's label (1: the nearest decides)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--height-scale", options->carry.height_scale,
                  "Weight of height differences against horizontal ones in the vote")
      ->check(CLI::Range(0.1, 20.0));
  cmd->add_flag("--plain", options->plain,
                "Carry every label, moving objects too, from the nearest point (the issue's "
                "baseline)");
  addSchemaOption(cmd, options->schema_path);
  cmd->add_flag("--json", options->json,
                "Print one JSON object: per target scan registration, carried_share, "
                "moving_points, moved_instances, timings, and with labels accuracy, miou, "
                "class_iou; with ICP and poses icp_translation_error_m, icp_rotation_error_deg");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addPropagateCommand);

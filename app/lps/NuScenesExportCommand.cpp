// `lps nuscenes-export`: predictions in the SemanticKITTI benchmark layout
// (PREDICTIONS/sequences/SCENE/predictions/FRAME.label, classes of the nuScenes schema) to the
// nuScenes panoptic challenge layout: OUT/panoptic/SPLIT/FRAME_panoptic.npz with
// challenge class * 1000 + instance, instances numbered 1..N per class per scene, plus
// OUT/SPLIT/submission.json. Name the frames by their lidar sample_data token.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "model/nuscenes/ChallengeNumbering.h"
#include "model/nuscenes/NuScenesSchema.h"
#include "model/nuscenes/PanopticNpz.h"

namespace lps::cli {
namespace {
namespace fs = std::filesystem;

struct NuScenesExportOptions {
  std::string predictions;
  std::string out;
  std::string split = "test";
  std::string schema_path;
  bool use_camera = false, use_radar = false, use_map = false, use_external = false;
};

struct SceneFiles {
  std::string scene;
  std::vector<fs::path> labels;  // sorted by name
};

// Every scene folder with a predictions/ folder, and no frame name twice (the challenge folder
// is flat, so a repeated name would overwrite another scan's file).
Result<std::vector<SceneFiles>> findPredictions(const std::string& root) {
  const fs::path sequences = fs::path(root) / "sequences";
  std::error_code ec;
  if (!fs::is_directory(sequences, ec)) {
    return badInput(root +
                    ": no sequences/ folder (expected PREDICTIONS/sequences/SCENE/"
                    "predictions/*.label)");
  }
  std::vector<SceneFiles> scenes;
  for (const auto& entry : fs::directory_iterator(sequences, ec)) {
    const fs::path folder = entry.path() / "predictions";
    if (!fs::is_directory(folder, ec)) continue;
    SceneFiles scene{entry.path().filename().string(), {}};
    for (const auto& file : fs::directory_iterator(folder, ec)) {
      if (file.path().extension() == ".label") scene.labels.push_back(file.path());
    }
    std::sort(scene.labels.begin(), scene.labels.end());
    scenes.push_back(std::move(scene));
  }
  if (ec) return badInput(sequences.string() + ": cannot list: " + ec.message());
  std::sort(scenes.begin(), scenes.end(),
            [](const SceneFiles& a, const SceneFiles& b) { return a.scene < b.scene; });
  std::map<std::string, std::string> seen;
  std::size_t total = 0;
  for (const auto& scene : scenes) {
    for (const auto& label : scene.labels) {
      const std::string frame = label.stem().string();
      auto [it, inserted] = seen.emplace(frame, label.string());
      if (!inserted) {
        return badInput("frame name " + frame + " occurs twice (" + it->second + " and " +
                        label.string() + "); name frames by their sample_data token");
      }
      ++total;
    }
  }
  if (total == 0) return badInput(sequences.string() + ": no predictions/*.label files found");
  return scenes;
}

Status writeSubmissionMeta(const NuScenesExportOptions& o) {
  nlohmann::json meta;
  meta["meta"] = {{"task", "segmentation"}, {"use_camera", o.use_camera},
                  {"use_lidar", true},      {"use_radar", o.use_radar},
                  {"use_map", o.use_map},   {"use_external", o.use_external}};
  const fs::path folder = fs::path(o.out) / o.split;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return badInput("cannot create " + folder.string() + ": " + ec.message());
  const std::string text = meta.dump(2) + "\n";
  return writeFileAtomically((folder / "submission.json").string(), text.data(), text.size());
}

int runNuScenesExport(const NuScenesExportOptions& o) {
  auto schema = LabelSchema::load(o.schema_path.empty() ? nuScenesSchemaPath() : o.schema_path);
  if (!schema) return fail(schema.error());
  auto scenes = findPredictions(o.predictions);
  if (!scenes) return fail(scenes.error());
  const fs::path panoptic_folder = fs::path(o.out) / "panoptic" / o.split;
  std::error_code ec;
  fs::create_directories(panoptic_folder, ec);
  if (ec) return fail(badInput("cannot create " + panoptic_folder.string() + ": " + ec.message()));
  ChallengeNumbering numbering(*schema);
  std::size_t written = 0;
  for (const auto& scene : *scenes) {
    numbering.startScene();
    for (const auto& path : scene.labels) {
      auto predictions = readLabelFile(path.string());
      if (!predictions) return fail(predictions.error());
      auto challenge = numbering.convertScan(*predictions);
      if (!challenge) return fail(badInput(path.string() + ": " + challenge.message()));
      const fs::path out = panoptic_folder / (path.stem().string() + "_panoptic.npz");
      const Status status = writePanopticNpz(out.string(), *challenge);
      if (!status) return fail(status.error());
      ++written;
    }
  }
  const Status meta = writeSubmissionMeta(o);
  if (!meta) return fail(meta.error());
  std::cout << "wrote " << written << " scans of " << scenes->size() << " scenes to "
            << panoptic_folder.string() << "\n";
  return kSuccess;
}

}  // namespace

void addNuScenesExportCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<NuScenesExportOptions>(
      app, run, "nuscenes-export",
      "Predictions to the nuScenes panoptic challenge format (.npz per scan)", runNuScenesExport);
  cmd->add_option("--predictions", options->predictions,
                  "PREDICTIONS folder: sequences/SCENE/predictions/FRAME.label")
      ->required();
  cmd->add_option("--out", options->out, "Results folder (panoptic/SPLIT/, SPLIT/)")->required();
  cmd->add_option("--split", options->split, "Evaluation set: train, val or test")
      ->check(CLI::IsMember({"train", "val", "test"}));
  addSchemaOption(cmd, options->schema_path, "nuScenes");
  cmd->add_flag("--use-camera", options->use_camera, "submission.json: camera input was used");
  cmd->add_flag("--use-radar", options->use_radar, "submission.json: radar input was used");
  cmd->add_flag("--use-map", options->use_map, "submission.json: map data was used");
  cmd->add_flag("--use-external", options->use_external, "submission.json: external data was used");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addNuScenesExportCommand);

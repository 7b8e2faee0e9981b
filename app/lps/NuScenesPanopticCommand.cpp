// `lps nuscenes-panoptic`: panoptic ground truth of one nuScenes scan from its lidarseg labels
// and annotated 3D boxes (model/nuscenes/PanopticFromBoxes.h), written as the Panoptic
// nuScenes `.npz`, or as a SemanticKITTI `.label` for `lps eval`. With --panoptic it converts
// an existing Panoptic nuScenes `.npz` instead (e.g. to the benchmark layout for `lps eval`).

#include <iostream>

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/nuscenes/LidarsegFile.h"
#include "model/nuscenes/NuScenesSchema.h"
#include "model/nuscenes/ObjectBox.h"
#include "model/nuscenes/PanopticFromBoxes.h"
#include "model/nuscenes/PanopticNpz.h"

namespace lps::cli {
namespace {

struct NuScenesPanopticOptions {
  std::string scan_path;
  std::string lidarseg_path;
  std::string boxes_path;
  std::string panoptic_path;
  std::string out_path;
  std::string schema_path;
  int min_points = PanopticFromBoxesOptions().min_points;
};

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int runNuScenesPanoptic(const NuScenesPanopticOptions& o) {
  const bool as_label = endsWith(o.out_path, ".label");
  if (!as_label && !endsWith(o.out_path, ".npz")) {
    return fail(badInput("--out " + o.out_path + ": expected a .npz or .label file name"));
  }
  auto schema = LabelSchema::load(o.schema_path.empty() ? nuScenesSchemaPath() : o.schema_path);
  if (!schema) return fail(schema.error());
  auto scan = readPointCloud(o.scan_path);
  if (!scan) return fail(scan.error());
  auto write = [&](const PanopticLabels& labels) {
    return as_label ? writeLabelFile(o.out_path, labels) : writePanopticNpz(o.out_path, labels);
  };
  if (!o.panoptic_path.empty()) {
    auto existing = readPanopticNpz(o.panoptic_path, scan->size());
    if (!existing) return fail(existing.error());
    const Status written = write(*existing);
    return written ? kSuccess : fail(written.error());
  }
  if (o.lidarseg_path.empty() || o.boxes_path.empty()) {
    return fail(badInput("nuscenes-panoptic needs --lidarseg and --boxes (or --panoptic)"));
  }
  auto lidarseg = readLidarsegFile(o.lidarseg_path, scan->size());
  if (!lidarseg) return fail(lidarseg.error());
  auto boxes = readObjectBoxes(o.boxes_path, *schema);
  if (!boxes) return fail(boxes.error());
  auto panoptic = panopticFromBoxes(*scan, *lidarseg, *boxes, *schema,
                                    PanopticFromBoxesOptions().minPoints(o.min_points));
  if (!panoptic) return fail(panoptic.error());
  const Status written = write(panoptic->labels);
  if (!written) return fail(written.error());
  std::cout << "instances: " << panoptic->instance_box.size() << "\n"
            << "instances dropped (< " << o.min_points
            << " points): " << panoptic->dropped_instances << "\n"
            << "points in several boxes: " << panoptic->points_in_several_boxes << "\n"
            << "points in a box of another class: " << panoptic->points_with_other_class << "\n";
  return kSuccess;
}

}  // namespace

void addNuScenesPanopticCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<NuScenesPanopticOptions>(
      app, run, "nuscenes-panoptic",
      "Panoptic ground truth of a nuScenes scan from lidarseg and 3D boxes", runNuScenesPanoptic);
  cmd->add_option("--scan", options->scan_path, "nuScenes .pcd.bin scan")->required();
  CLI::Option* lidarseg =
      cmd->add_option("--lidarseg", options->lidarseg_path, "Its _lidarseg.bin labels");
  CLI::Option* boxes = cmd->add_option(
      "--boxes", options->boxes_path,
      "JSON list of {token, class, center [x,y,z], size [w,l,h], yaw} in the LiDAR frame");
  cmd->add_option("--panoptic", options->panoptic_path,
                  "Convert this Panoptic nuScenes _panoptic.npz instead of building one")
      ->excludes(lidarseg)
      ->excludes(boxes);
  cmd->add_option("--out", options->out_path,
                  "Output _panoptic.npz (class*1000+instance) or SemanticKITTI .label")
      ->required();
  cmd->add_option("--min-points", options->min_points,
                  "Instances with fewer points are dropped (default 15)")
      ->check(CLI::Range(1, 1 << 30));
  addSchemaOption(cmd, options->schema_path, "nuScenes");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addNuScenesPanopticCommand);

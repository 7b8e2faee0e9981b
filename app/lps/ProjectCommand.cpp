// `lps project`: the colourised range image of a scan as a PNG.

#include "app/lps/CliSupport.h"
#include "app/lps/ScanInput.h"
#include "app/lps/Subcommands.h"
#include "model/colouring/PointColouring.h"
#include "model/colouring/RgbPng.h"
#include "model/io/AtomicFile.h"

namespace lps::cli {
namespace {

struct ProjectOptions {
  ScanInput input;
  std::string channel = "range";
  std::string out_path;
  int row_scale = 1;
};

Result<std::vector<Rgb>> coloursFor(const ProjectOptions& o, const Scan& scan,
                                    const PanopticLabels& labels) {
  if (o.channel == "range") return scalarColours(pointRanges(scan), 0.f, 80.f);
  if (o.channel == "intensity") return scalarColours(pointIntensities(scan), 0.f, 1.f);
  if (labels.empty()) return badInput("--channel " + o.channel + " needs --labels");
  if (o.channel == "instance") return instanceColours(labels);
  auto schema = loadSchemaFor(o.input.schema_path, scan);
  if (!schema) return schema.error();
  return semanticColours(labels, *schema);
}

int runProject(const ProjectOptions& o) {
  auto in = o.input.load();
  if (!in) return fail(in.error());
  const ProjectedScan& projected = in->projected;
  for (const auto& w : projected.assignment.warnings) warn(w);
  auto colours = coloursFor(o, in->scan, in->labels);
  if (!colours) return fail(colours.error());
  const RangeImage& img = projected.image;
  const std::vector<Rgb> pixels = rangeImageColours(img, *colours);
  const int rows = img.height() * o.row_scale;
  std::vector<Rgb> scaled;
  scaled.reserve(static_cast<std::size_t>(rows) * img.width());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < img.width(); ++c)
      scaled.push_back(pixels[img.pixelIndex(r / o.row_scale, c)]);
  }
  auto png = encodeRgbPng(scaled, img.width(), rows);
  if (!png) return fail(png.error());
  const Status written = writeFileAtomically(o.out_path, png->data(), png->size());
  if (!written) return fail(written.error());
  return kSuccess;
}

}  // namespace

void addProjectCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<ProjectOptions>(
      app, run, "project", "Write the colourised range image as PNG", runProject);
  options->input.addOptions(*cmd);
  cmd->add_option("--channel", options->channel, "What to colour")
      ->check(CLI::IsMember({"range", "intensity", "label", "instance"}));
  cmd->add_option("--out", options->out_path, "Output PNG")->required();
  cmd->add_option("--row-scale", options->row_scale, "Stretch each row to N pixels")
      ->check(CLI::Range(1, 32));
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addProjectCommand);

// `lps model-info`: what a weights file holds: architecture, parameters per top-level module,
// input size, classes and provenance.

#include <nlohmann/json.hpp>

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "inference/WeightsFile.h"

namespace lps::cli {
namespace {

struct ModelInfoOptions {
  std::string model;
  bool json = false;
};

int runModelInfo(const ModelInfoOptions& o) {
  auto summary = inference::describeWeightsFile(o.model);
  if (!summary) return fail(summary.error());
  const auto& c = summary->config;
  const auto& m = summary->metadata;
  if (o.json) {
    nlohmann::json j;
    j["architecture"] = nlohmann::json::parse(m.architecture_json);
    j["input_size"] = {m.input_height, m.input_width};
    j["parameters"] = summary->total_parameters;
    j["parameters_per_module"] = nlohmann::json::object();
    for (const auto& [name, count] : summary->parameters_per_module) {
      j["parameters_per_module"][name] = count;
    }
    j["buffers"] = summary->buffers;
    j["schema"] = m.schema_name;
    j["classes"] = m.class_names;
    j["input_mean"] = m.mean;
    j["input_std"] = m.std;
    j["format_version"] = m.format_version;
    j["provenance"] = m.provenance;
    std::cout << j.dump(2) << "\n";
    return kSuccess;
  }
  std::cout << "preset              " << c.preset << "\n"
            << "input size          " << m.input_height << " x " << m.input_width << " (projection "
            << c.projection_rows << " x " << c.projection_width << ")\n"
            << "encoder             EfficientNet width " << c.encoder_width << ", depth "
            << c.encoder_depth << "; REN "
            << (c.use_range_encoder ? "width " + std::to_string(c.ren_width) : std::string("off"))
            << "\n"
            << "proximity conv      "
            << (c.use_proximity_conv
                    ? std::to_string(c.pcm_search_grid) + "x" + std::to_string(c.pcm_search_grid) +
                          " search, " + std::to_string(c.pcm_kernel) + "x" +
                          std::to_string(c.pcm_kernel) + " kernel"
                    : std::string("off (plain conv)"))
            << "\n"
            << "FPN channels        " << c.fpn_channels << ", range fusion "
            << inference::toString(c.range_fusion) << "\n"
            << "semantic head       " << (c.range_guided_heads ? "range-guided" : "plain")
            << " RDPC/RLSFE\n"
            << "classes             " << c.num_classes << " (" << m.schema_name << ", "
            << c.numThingClasses() << " things)\n"
            << "parameters          " << summary->total_parameters << "\n";
  for (const auto& [name, count] : summary->parameters_per_module) {
    std::cout << "  " << name << std::string(name.size() < 18 ? 18 - name.size() : 1, ' ') << count
              << "\n";
  }
  std::cout << "provenance          " << m.provenance << "\n";
  return kSuccess;
}

}  // namespace

void addModelInfoCommand(CLI::App& app, Runner& run) {
  const auto [cmd, o] = addSubcommand<ModelInfoOptions>(
      app, run, "model-info", "Architecture and parameters of a model file", runModelInfo);
  cmd->add_option("model", o->model, "Weights file (.h5)")->required();
  cmd->add_flag("--json", o->json, "Print one JSON object");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addModelInfoCommand);

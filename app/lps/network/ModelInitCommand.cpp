// `lps model-init`: a randomly initialised EfficientLPS (Xavier, biases 0, BN weight 1), for
// training and tests.

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "inference/WeightsFile.h"

namespace lps::cli {
namespace {

struct ModelInitOptions {
  std::string preset = "lite";
  std::string out;
  std::string schema_path;
  uint64_t seed = 0;
};

int runModelInit(const ModelInitOptions& o) {
  auto config = inference::EfficientLpsConfig::fromPreset(o.preset);
  if (!config) return fail(config.error());
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  if (Status s = inference::createRandomWeightsFile(*config, *schema, o.seed, o.out); !s) {
    return fail(s.error());
  }
  std::cout << "wrote " << o.out << " (preset " << o.preset << ", seed " << o.seed << ", input "
            << config->input_height << " x " << config->input_width << ")\n";
  return kSuccess;
}

}  // namespace

void addModelInitCommand(CLI::App& app, Runner& run) {
  const auto [cmd, o] = addSubcommand<ModelInitOptions>(
      app, run, "model-init", "Write a randomly initialised model", runModelInit);
  cmd->add_option("--preset", o->preset, "lite (CPU default) or b5 (paper scale)")
      ->check(CLI::IsMember({"lite", "b5"}));
  cmd->add_option("--out", o->out, "Weights file to write (.h5)")->required();
  cmd->add_option("--seed", o->seed, "Random seed (default 0)");
  addSchemaOption(cmd, o->schema_path);
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addModelInitCommand);

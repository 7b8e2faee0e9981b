#pragma once
// Each subcommand file registers itself: LPS_SUBCOMMAND(addXCommand) at the end of the file
// adds `void addXCommand(CLI::App&, Runner&)` to the list main() walks. The function adds the
// subcommand to the CLI11 app and sets `run` when that subcommand is selected.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace lps::cli {

using Runner = std::function<int()>;
using SubcommandFactory = void (*)(CLI::App&, Runner&);

inline std::vector<SubcommandFactory>& subcommandFactories() {
  static std::vector<SubcommandFactory> factories;
  return factories;
}

struct SubcommandRegistration {
  explicit SubcommandRegistration(SubcommandFactory f) { subcommandFactories().push_back(f); }
};

// A subcommand and the options its flags fill, shared with the callback.
template <class Options>
struct Subcommand {
  CLI::App* cmd = nullptr;
  std::shared_ptr<Options> options;
};

// Adds subcommand `name` to `parent`; selecting it sets `run` to `body(options)`. Every command
// file declares itself so: `const auto [cmd, options] = addSubcommand<XOptions>(app, run, ...)`.
template <class Options, class Body>
Subcommand<Options> addSubcommand(CLI::App& parent, Runner& run, const std::string& name,
                                  const std::string& description, Body body) {
  Subcommand<Options> sub{parent.add_subcommand(name, description), std::make_shared<Options>()};
  sub.cmd->callback(
      [options = sub.options, body, &run] { run = [options, body] { return body(*options); }; });
  return sub;
}

// --schema: a label schema YAML; empty loads `default_schema` (SemanticKITTI's or nuScenes').
inline CLI::Option* addSchemaOption(CLI::App* cmd, std::string& path,
                                    const std::string& default_schema = "SemanticKITTI") {
  return cmd->add_option("--schema", path, "Label schema YAML (default: " + default_schema + ")");
}

}  // namespace lps::cli

#define LPS_SUBCOMMAND(factory)                                                   \
  namespace {                                                                     \
  const ::lps::cli::SubcommandRegistration lps_subcommand_registration(&factory); \
  }

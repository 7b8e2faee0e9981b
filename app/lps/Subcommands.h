#pragma once
// Each subcommand file registers itself: LPS_SUBCOMMAND(addXCommand) at the end of the file
// adds `void addXCommand(CLI::App&, Runner&)` to the list main() walks. The function adds the
// subcommand to the CLI11 app and sets `run` when that subcommand is selected.

#include <CLI/CLI.hpp>
#include <functional>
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

}  // namespace lps::cli

#define LPS_SUBCOMMAND(factory) \
  namespace { const ::lps::cli::SubcommandRegistration lps_subcommand_registration(&factory); }

#pragma once
// Each subcommand adds itself to the CLI11 app and sets `run` when it is selected.

#include <CLI/CLI.hpp>
#include <functional>

namespace lps::cli {

using Runner = std::function<int()>;

void addInfoCommand(CLI::App& app, Runner& run);
void addProjectCommand(CLI::App& app, Runner& run);

}  // namespace lps::cli

// `lps`: the batch command line of LPS Studio.

#include <exception>
#include <iostream>

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"

int main(int argc, char** argv) {
  CLI::App app{"lps: LiDAR panoptic segmentation tools (LPS Studio)"};
  app.require_subcommand(1);
  lps::cli::Runner run;
  for (auto factory : lps::cli::subcommandFactories()) factory(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : lps::cli::kBadInput;
  }
  try {
    return run ? run() : lps::cli::kInternalError;
  } catch (const std::exception& e) {
    std::cerr << "lps: internal error: " << e.what() << "\n";
    return lps::cli::kInternalError;
  }
}

// `lps check-held-out`: refuses (exit code of bad input) when a dataset holds a scan of the
// validation set, recognised by its points however it is stored; the adaptation script runs it
// on the real unlabelled scans before anything is trained on them.

#include <iostream>

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "inference/training/HeldOutScans.h"

namespace lps::cli {
namespace {

struct CheckHeldOutOptions {
  std::string dataset, held_out;
};

int runCheckHeldOut(const CheckHeldOutOptions& o) {
  auto candidates = inference::allScansOf(o.dataset);
  if (!candidates) return fail(candidates.error());
  auto held_out = inference::allScansOf(o.held_out);
  if (!held_out) return fail(held_out.error());
  auto matches = inference::findHeldOutScans(*candidates, *held_out);
  if (!matches) return fail(matches.error());
  for (const auto& m : *matches) {
    std::cerr << "held out: " << m.scan_path << " is " << m.held_out_path << "\n";
  }
  if (!matches->empty()) {
    return fail(badInput(o.dataset + ": " + std::to_string(matches->size()) + " of its " +
                         std::to_string(candidates->size()) + " scans are validation scans of " +
                         o.held_out));
  }
  std::cout << "none of the " << candidates->size() << " scans of " << o.dataset
            << " is one of the " << held_out->size() << " scans of " << o.held_out << "\n";
  return kSuccess;
}

}  // namespace

void addCheckHeldOutCommand(CLI::App& app, Runner& run) {
  const auto [cmd, o] = addSubcommand<CheckHeldOutOptions>(
      app, run, "check-held-out",
      "Fail when a dataset holds a validation scan (same points, any format)", runCheckHeldOut);
  cmd->add_option("--dataset", o->dataset, "SemanticKITTI-layout dataset to check")->required();
  cmd->add_option("--held-out", o->held_out, "Validation dataset (every scan of it)")->required();
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addCheckHeldOutCommand);

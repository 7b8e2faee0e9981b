#pragma once
// The options every batch subcommand shares for splitting its scan list: --shard K/N for array
// jobs, the MPI rank under mpirun, and --force to redo outputs that are already complete.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "app/lps/ProcessGroup.h"
#include "model/core/Result.h"
#include "model/jobs/ShardSpec.h"

namespace lps::cli {

struct BatchShardOptions {
  std::string shard;  // "K/N", empty: the whole list (or this rank's part under mpirun)
  bool force = false;

  // Adds --shard, and --force when `resumable` (commands that skip complete outputs).
  void addOptions(CLI::App& command, bool resumable);
  // The part of the list this process does: --shard, else rank/size of the group. --shard under
  // an MPI job of several ranks is an error (the ranks already split the list).
  Result<ShardSpec> resolve(const ProcessGroup& group) const;
  // resolve(), for commands whose rank 0 must gather the ranks' results: an error too when the
  // ranks cannot communicate (a build without MPI); `merge_hint` says how to merge shards.
  Result<ShardSpec> resolveGathered(const ProcessGroup& group, const std::string& merge_hint) const;
};

// Rank 0's pass over the reports gatherOnRoot gave (encodeRankReport): `add` gets the body of
// each rank that succeeded, in rank order, with "rank R" to name it, until something fails.
// Returns the first error (a rank's own or add's); later ranks' errors are printed, so every
// rank's problem reaches the user.
using AddRankBody = std::function<Status(const std::string& who, const std::string& body)>;
Status combineRankReports(const std::vector<std::string>& reports, const AddRankBody& add);

// "rank 1/2: " under a launcher of several ranks, "" otherwise (prefix of progress lines).
std::string rankPrefix(const ProcessGroup& group);

}  // namespace lps::cli

#include "app/lps/BatchSharding.h"

#include <iostream>

namespace lps::cli {

void BatchShardOptions::addOptions(CLI::App& command, bool resumable) {
  command.add_option("--shard", shard,
                     "Do only shard K of N (K from 0, e.g. $SLURM_ARRAY_TASK_ID/"
                     "$SLURM_ARRAY_TASK_COUNT): scans K, K+N, K+2N, ... of the sorted list");
  if (resumable) {
    command.add_flag("--force", force, "Redo scans whose outputs already exist and are complete");
  }
}

Result<ShardSpec> BatchShardOptions::resolve(const ProcessGroup& group) const {
  if (!shard.empty()) {
    if (group.size() > 1) {
      return badInput("--shard " + shard + " cannot be combined with " +
                      std::to_string(group.size()) +
                      " MPI ranks: the ranks already split the scan list");
    }
    return parseShard(shard);
  }
  return ShardSpec{group.rank(), group.size()};
}

Result<ShardSpec> BatchShardOptions::resolveGathered(const ProcessGroup& group,
                                                     const std::string& merge_hint) const {
  if (!group.communicates()) {
    return badInput(
        "this lps is built without MPI, so ranks cannot combine their results: run each with "
        "--shard K/N --tallies-out FILE and merge with " +
        merge_hint);
  }
  return resolve(group);
}

Status combineRankReports(const std::vector<std::string>& reports, const AddRankBody& add) {
  Status first_error = Status::ok();
  for (std::size_t r = 0; r < reports.size(); ++r) {
    const std::string who = "rank " + std::to_string(r);
    const RankReport report = decodeRankReport(reports[r]);
    Status s = Status::ok();
    if (!report.error.empty()) {
      s = badInput(who + ": " + report.error);
    } else if (first_error) {
      s = add(who, report.body);
    }
    if (!s) {
      if (first_error) {
        first_error = s;
      } else {
        std::cerr << "lps: error: " << s.message() << "\n";
      }
    }
  }
  return first_error;
}

std::string rankPrefix(const ProcessGroup& group) {
  if (group.size() == 1) return "";
  return "rank " + std::to_string(group.rank()) + "/" + std::to_string(group.size()) + ": ";
}

}  // namespace lps::cli

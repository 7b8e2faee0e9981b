#pragma once
// The tallies of one shard of `lps pseudo search` as text, so the shards that MPI ranks or array
// jobs evaluated combine into the tallies of one process: rank 0 gathers them, or
// `lps pseudo search --merge-tallies` reads the files of --tallies-out.
//
// Each grid point's tallies are a PanopticTallyFile block (exact: scan positions and
// hexadecimal floats), so the merged scores and the best setting equal one process's exactly.
//
// Format: "lps-pseudo-search-tallies 1", then "grid_key K", "grid_points G",
// "detection_runs D", "network_seconds S", "post_processing_seconds S" (hexadecimal floats),
// then per grid point "point SECONDS BYTES" followed by BYTES bytes of its tally block.

#include <string>

#include "inference/pseudo/PseudoSearch.h"
#include "model/core/Result.h"
#include "model/jobs/PanopticTallyFile.h"

namespace lps::inference {

std::string serialiseSearchTallies(const PseudoSearchTallies& tallies);
// `source` names the file or rank in error messages.
Result<PseudoSearchTallies> parseSearchTallies(const std::string& text, const std::string& source);

// Adds `part` to `whole`: the same search (schema, min_points, scans, grid) and other scans.
Status mergeSearchTallies(PseudoSearchTallies& whole, const PseudoSearchTallies& part,
                          const std::string& part_source);

// True when the tallies hold every scan of the search.
bool searchTalliesComplete(const PseudoSearchTallies& tallies);

}  // namespace lps::inference

#pragma once
// Whether a batch job's output for one scan is already there and whole, so a re-run can skip it.
// Outputs are written atomically (temporary file, then rename), so a file that exists with the
// size its scan implies is complete; a wrong size means an older, different scan or a file
// written by something else, and the scan is done again.

#include <cstddef>
#include <string>

#include "model/core/Result.h"

namespace lps {

// Points of a scan from its file size alone, for the fixed-record formats: KITTI .bin (16 bytes
// per point) and nuScenes .pcd.bin (20). An error for a missing file, a size that is not a whole
// number of points, or another format (then the scan must be read to know).
Result<std::size_t> scanPointCountFromSize(const std::string& scan_path);

// True when `path` is a regular file of exactly `bytes` bytes.
bool fileHasSize(const std::string& path, std::size_t bytes);

// A .label file for a scan of `points` points (4 bytes per point).
inline bool labelFileComplete(const std::string& path, std::size_t points) {
  return fileHasSize(path, 4 * points);
}

}  // namespace lps

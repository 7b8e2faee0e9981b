#pragma once
// Crash-safe file replacement: write a temporary file in the target's folder, fsync, rename.
// A reader never sees a half-written file and a failed write leaves the old file intact.

#include <cstddef>
#include <string>

#include "model/core/ChainedSetter.h"
#include "model/core/Result.h"

namespace lps {

struct AtomicWriteOptions {
  // Keep the file being replaced as `<path>.bak` (hard link, so no extra copy).
  bool keep_backup = false;
  LPS_SETTER(keepBackup, keep_backup)
};

Status writeFileAtomically(const std::string& path, const void* data, std::size_t bytes,
                           const AtomicWriteOptions& options = {});

// write(2) until every byte is out (retries on EINTR and short writes); false on an error.
bool writeAllToDescriptor(int fd, const void* data, std::size_t bytes);
// fsync of a folder, so a new or renamed entry in it survives a power loss.
void syncFolder(const std::string& folder);

// Whole file into memory, with a message naming the file on failure.
Result<std::string> readWholeFile(const std::string& path);

}  // namespace lps

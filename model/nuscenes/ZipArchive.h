#pragma once
// Zip archives held in memory, through libzip: an .npz file is a zip of .npy members.
// Building in memory lets the caller write the finished archive atomically.

#include <string>
#include <utility>
#include <vector>

#include "model/core/Result.h"

namespace lps {

// One member's uncompressed bytes, CRC-checked. `origin` names the archive in messages; a
// missing member is reported with the names the archive does hold.
Result<std::string> readZipMember(const std::string& archive, const std::string& member,
                                  const std::string& origin);

// A deflate-compressed archive of (name, bytes) members, with a fixed timestamp so the same
// members always give the same archive bytes.
Result<std::string> buildZipArchive(
    const std::vector<std::pair<std::string, std::string>>& members);

}  // namespace lps

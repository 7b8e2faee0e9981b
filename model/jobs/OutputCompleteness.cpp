#include "model/jobs/OutputCompleteness.h"

#include <filesystem>

namespace lps {

namespace fs = std::filesystem;

Result<std::size_t> scanPointCountFromSize(const std::string& scan_path) {
  const std::string name = fs::path(scan_path).filename().string();
  auto endsWith = [&](const std::string& tail) {
    return name.size() >= tail.size() &&
           name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  const bool nuscenes = endsWith(".pcd.bin");
  if (!nuscenes && !endsWith(".bin")) {
    return badInput(scan_path + ": no fixed bytes per point for this format");
  }
  const std::uintmax_t record = nuscenes ? 20 : 16;
  std::error_code ec;
  const auto bytes = fs::file_size(scan_path, ec);
  if (ec) return badInput(scan_path + ": cannot read the size: " + ec.message());
  if (bytes % record != 0) {
    return badInput(scan_path + ": " + std::to_string(bytes) + " bytes is not a multiple of " +
                    std::to_string(record) + " (bytes per point)");
  }
  return static_cast<std::size_t>(bytes / record);
}

bool fileHasSize(const std::string& path, std::size_t bytes) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  const auto size = fs::file_size(path, ec);
  return !ec && size == bytes;
}

}  // namespace lps

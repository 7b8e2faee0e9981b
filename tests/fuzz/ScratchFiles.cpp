#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/fuzz/FuzzTarget.h"

namespace lps::fuzz {
namespace fs = std::filesystem;

namespace {
struct ScratchFolder {
  ScratchFolder()
      : path((fs::temp_directory_path() / ("lps-fuzz-" + std::to_string(::getpid()))).string()) {
    fs::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string path;
};
}  // namespace

const std::string& scratchFolder() {
  static const ScratchFolder folder;
  return folder.path;
}

std::string writeScratchFile(const std::string& relative, const std::string& bytes) {
  const fs::path path = fs::path(scratchFolder()) / relative;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

}  // namespace lps::fuzz

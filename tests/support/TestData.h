#pragma once
// Test helpers: where the shared real data lives, and temporary folders that clean up.

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

namespace lps::test {

// The checkout's folders, as configured (tests/support/TestPaths.cpp).
std::string configuredSharedDataDir();
std::string sourceDir();
std::string binaryDir();

inline std::string sharedData(const std::string& relative = "") {
  const char* env = std::getenv("LPS_SHARED_DATA");
  const std::string base = env && *env ? env : configuredSharedDataDir();
  return relative.empty() ? base : base + "/" + relative;
}

inline bool haveSharedData() {
  return std::filesystem::is_directory(sharedData("semantickitti/sequences/00"));
}

inline std::string sourcePath(const std::string& relative) { return sourceDir() + "/" + relative; }

inline std::string binaryPath(const std::string& relative) { return binaryDir() + "/" + relative; }

// A fresh folder under the system temp dir, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("lps-test-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::add, ec);
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path() const { return path_.string(); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace lps::test

// Skips the test, with the reason, when ../shared/data is not present.
#define LPS_REQUIRE_SHARED_DATA()                                                       \
  do {                                                                                  \
    if (!::lps::test::haveSharedData())                                                 \
      GTEST_SKIP() << "shared test data not found at " << ::lps::test::sharedData()     \
                   << " (set LPS_SHARED_DATA or place ../shared/data beside the repo)"; \
  } while (0)

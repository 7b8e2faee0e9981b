#pragma once
// Helpers of the batch CLI tests: the files of an output set, running the built lps (alone or
// under `mpirun -np 2`), and a job killed as soon as a file appears.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "inference/WeightsFile.h"
#include "model/io/ResourcePaths.h"
#include "model/io/SemanticKittiDataset.h"
#include "tests/support/RunCommand.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TinyArchitecture.h"

extern char** environ;

namespace lps::test {

// Relative path -> bytes of every file under ROOT/sequences.
using FileSet = std::map<std::string, std::string>;

inline FileSet filesUnder(const std::string& root) {
  namespace fs = std::filesystem;
  FileSet files;
  const fs::path base = fs::path(root) / "sequences";
  if (!fs::exists(base)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(base)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    if (name[0] == '.') continue;  // a temporary file a killed writer left behind
    files[fs::relative(entry.path(), root).string()] = readWholeFileForTest(entry.path());
  }
  return files;
}

// Files of `files` whose name ends with `suffix` (".label": labels of every kind).
inline std::size_t filesEndingIn(const FileSet& files, const std::string& suffix) {
  std::size_t n = 0;
  for (const auto& [path, bytes] : files) {
    n += path.size() >= suffix.size() &&
         path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  return n;
}

// Checks that shard k of n wrote the label file of every scan at positions k, k + n, ... of the
// sorted list (round robin) under OUT/sequences/NN/<labels_folder>/; returns how many it owns.
inline std::size_t expectShardWroteItsScans(const std::string& out,
                                            const std::vector<ScanEntry>& sorted, int k, int n,
                                            const std::string& labels_folder) {
  namespace fs = std::filesystem;
  std::size_t owned = 0;
  for (std::size_t i = k; i < sorted.size(); i += n) {
    ++owned;
    const fs::path label = fs::path(out) / "sequences" / sorted[i].sequence / labels_folder /
                           (sorted[i].frame + ".label");
    EXPECT_TRUE(fs::exists(label)) << label;
  }
  return owned;
}

inline CommandResult lps(const std::string& args) { return runCommand(lpsBinary() + " " + args); }

// What the batch suites run on: a simulated dataset of sequences 00 and 03, two scans each, at
// DATASET and a tiny random-weight model (seed 7) at MODEL. False, with the failure reported,
// when either could not be made.
inline bool makeSimulatedDatasetAndTinyModel(const std::string& dataset, const std::string& model) {
  const CommandResult sim =
      lps("simulate --out " + dataset + " --sequences 00,03 --scans 2 --seed 4");
  EXPECT_EQ(sim.exit_code, 0) << sim.err;
  auto schema = LabelSchema::load(defaultSchemaPath());
  EXPECT_TRUE(schema) << schema.message();
  if (sim.exit_code != 0 || !schema) return false;
  const Status made = inference::createRandomWeightsFile(tinyArchitecture(), *schema, 7, model);
  EXPECT_TRUE(made) << made.message();
  return made.isOk();
}

inline bool haveMpirun() {
  const std::string mpirun = LPS_TEST_MPIRUN;
  return !mpirun.empty() && mpirun.find("NOTFOUND") == std::string::npos &&
         ::access(mpirun.c_str(), X_OK) == 0;
}

inline CommandResult mpirun2(const std::string& args) {
  return runCommand(std::string(LPS_TEST_MPIRUN) + " --allow-run-as-root --oversubscribe -np 2 " +
                    lpsBinary() + " " + args);
}

#define REQUIRE_MPIRUN()                                                                  \
  do {                                                                                    \
    if (!::lps::test::haveMpirun()) GTEST_SKIP() << "mpirun not installed (openmpi-bin)"; \
  } while (0)

inline nlohmann::json parseJson(const CommandResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what() << "\n" << r.out << "\n" << r.err;
    return {};
  }
}

// Starts `args` (args[0] the binary, output to /dev/null) and kills it with SIGKILL as soon as
// `started_writing()` holds (or after 60 s). True when the process died of the signal, i.e. it
// had not finished.
inline bool killWhen(std::vector<std::string> args, const std::function<bool()>& started_writing) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!started_writing() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFSIGNALED(status);
}

}  // namespace lps::test

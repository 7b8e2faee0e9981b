#pragma once
// Runs a command line through the shell and collects its exit code, stdout and stderr.

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/support/TestData.h"

namespace lps::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline CommandResult runCommand(const std::string& command_line) {
  TempDir dir;
  const std::string out_file = dir.file("stdout"), err_file = dir.file("stderr");
  const std::string full = command_line + " >" + out_file + " 2>" + err_file + " </dev/null";
  const int status = std::system(full.c_str());
  auto slurp = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  return r;
}

inline std::string lpsBinary() { return binaryPath("app/lps"); }

}  // namespace lps::test

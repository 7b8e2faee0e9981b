#pragma once
// One fuzz target per parser of outside input (tests/fuzz/targets/*.cpp). A target is a parse
// function and a seed corpus of valid files, written by the project's own writers or by hand.
//
// Built into test_fuzz (the default), LPS_FUZZ_TARGET registers a GoogleTest that runs every
// seed and its deterministic variants (tests/fuzz/Mutations.h) through the parser: each must end
// in a parsed value or an error with a message, with no exception escaping and no allocation
// past kFuzzAllocationLimit; under ASan/UBSan (-DLPS_SANITIZE) also no memory error or
// undefined behaviour. Built with -DLPS_FUZZ=ON (clang), each target file becomes a libFuzzer
// executable `fuzz_NAME` instead (LLVMFuzzerTestOneInput); its seeds are written as a starting
// corpus with `LPS_FUZZ_SEED_DIR=DIR build/tests/fuzz/test_fuzz`.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/core/Result.h"
#include "tests/fuzz/Mutations.h"

namespace lps::fuzz {

// Inputs are at most a few hundred kB: a parser asking for more than this is trusting a length
// or count field it read.
constexpr std::size_t kFuzzAllocationLimit = std::size_t{256} << 20;

struct ParseOutcome {
  bool parsed = false;
  std::string message;  // the error, when not parsed
};

template <class T>
ParseOutcome outcomeOf(const Result<T>& result) {
  return result ? ParseOutcome{true, ""} : ParseOutcome{false, result.message()};
}
inline ParseOutcome outcomeOf(const Status& status) {
  return status ? ParseOutcome{true, ""} : ParseOutcome{false, status.message()};
}

using ParseFunction = std::function<ParseOutcome(const std::string& bytes)>;

struct Seed {
  std::string name;
  std::string bytes;
  MutationOptions options;
};

// A folder for parsers that read a path, made once per process and removed at exit.
const std::string& scratchFolder();
// Writes `bytes` to scratchFolder()/relative (making its folders) and returns the path.
std::string writeScratchFile(const std::string& relative, const std::string& bytes);

// The GoogleTest body: every seed must parse; then every variant of every seed is run.
void runFuzzCorpus(const std::string& target, const std::vector<Seed>& seeds,
                   const ParseFunction& parse);

}  // namespace lps::fuzz

#ifdef LPS_LIBFUZZER
#define LPS_FUZZ_TARGET(Name, parse, seeds)                                      \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) { \
    (void)parse(std::string(reinterpret_cast<const char*>(data), size));         \
    return 0;                                                                    \
  }
#else
#include <gtest/gtest.h>
#define LPS_FUZZ_TARGET(Name, parse, seeds) \
  TEST(Fuzz, Name) { ::lps::fuzz::runFuzzCorpus(#Name, seeds(), parse); }
#endif

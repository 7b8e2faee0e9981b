// runFuzzCorpus: the deterministic CTest run of one fuzz target (see FuzzTarget.h).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "tests/fuzz/AllocationGuard.h"
#include "tests/fuzz/FuzzTarget.h"
#include "tests/support/TestData.h"

namespace lps::fuzz {
namespace {
namespace fs = std::filesystem;

void writeFile(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Empty when `parse` handled `bytes` properly; else what went wrong. `outcome` is the parse's.
std::string misbehaviour(const ParseFunction& parse, const std::string& bytes,
                         ParseOutcome& outcome) {
  resetRefusedAllocations();
  outcome = ParseOutcome{false, ""};
  try {
    outcome = parse(bytes);
    if (const std::size_t refused = largestRefusedAllocation()) {
      return "asked for " + std::to_string(refused) + " bytes (limit " +
             std::to_string(kFuzzAllocationLimit) + ")";
    }
    if (!outcome.parsed && outcome.message.empty()) return "rejected the input without a message";
    return "";
  } catch (const std::exception& e) {
    return std::string("an exception escaped: ") + e.what();
  } catch (...) {
    return "a non-standard exception escaped";
  }
}

}  // namespace

void runFuzzCorpus(const std::string& target, const std::vector<Seed>& seeds,
                   const ParseFunction& parse) {
  ASSERT_FALSE(seeds.empty());
  if (const char* dir = std::getenv("LPS_FUZZ_SEED_DIR")) {
    for (const Seed& seed : seeds) writeFile(fs::path(dir) / target / seed.name, seed.bytes);
  }
  constexpr std::size_t kReported = 5;
  std::size_t inputs = 0, parsed_count = 0, failures = 0;
  for (const Seed& seed : seeds) {
    ParseOutcome seed_outcome;
    const std::string seed_problem = misbehaviour(parse, seed.bytes, seed_outcome);
    EXPECT_TRUE(seed_outcome.parsed && seed_problem.empty())
        << target << " seed '" << seed.name << "' must be a valid file: " << seed_problem
        << seed_outcome.message;
    forEachMutation(
        seed.bytes, seed.options, [&](const std::string& variant, const std::string& what) {
          ++inputs;
          ParseOutcome outcome;
          const std::string problem = misbehaviour(parse, variant, outcome);
          parsed_count += outcome.parsed;
          if (problem.empty()) return;
          if (++failures > kReported) return;
          const fs::path saved = fs::path(test::binaryDir()) / "fuzz-failures" /
                                 (target + "-" + seed.name + "-" + std::to_string(inputs) + ".bin");
          writeFile(saved, variant);
          ADD_FAILURE() << target << " on seed '" << seed.name << "' " << what << ": " << problem
                        << " (input saved to " << saved.string() << ")";
        });
  }
  std::cout << "[ fuzz     ] " << target << ": " << inputs << " inputs from " << seeds.size()
            << " seed(s), " << parsed_count << " parsed, " << inputs - parsed_count
            << " rejected with a message, " << failures << " misbehaved" << std::endl;
  ::testing::Test::RecordProperty("inputs", static_cast<int>(inputs));
  EXPECT_EQ(failures, 0u);
}

}  // namespace lps::fuzz

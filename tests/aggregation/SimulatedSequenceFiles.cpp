#include "tests/aggregation/SimulatedSequenceFiles.h"

#include "tests/aggregation/SimulatedSequence.h"

namespace lps::test {

bool writeSimulatedTestSequence(const std::string& folder, int scans, uint64_t seed) {
  auto written = writeSimulatedSequence(SequenceSimulator(simulatedSequenceOptions(scans, seed), 0),
                                        folder, 2);
  EXPECT_TRUE(written) << written.message();
  return written.isOk();
}

}  // namespace lps::test

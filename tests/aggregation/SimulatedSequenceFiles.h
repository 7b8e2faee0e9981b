#pragma once
// Writes a simulated sequence for the GUI test without pulling the simulator's headers into a
// file that includes the 3D view (both define an lps::Ray).

#include <cstdint>
#include <string>

namespace lps::test {

// `folder` becomes a SemanticKITTI sequence folder; false (with a test failure) on error.
bool writeSimulatedTestSequence(const std::string& folder, int scans, uint64_t seed);

}  // namespace lps::test

#pragma once
// Wall-clock time for the project database (events, heartbeats), injectable so that tests move
// time instead of sleeping.

#include <chrono>
#include <cstdint>
#include <functional>

namespace lps {

// Milliseconds since the Unix epoch.
using WorkflowClock = std::function<int64_t()>;

inline int64_t systemMillis() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

inline WorkflowClock systemWorkflowClock() { return &systemMillis; }

}  // namespace lps

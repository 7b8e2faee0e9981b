#pragma once
// Milliseconds spent per pipeline stage, for the StageTimings that predictions report.

#include <chrono>

namespace lps::inference {

using StageClock = std::chrono::steady_clock;

// Time since `start` in ms; `start` moves on to now, ready for the next stage.
inline double msSince(StageClock::time_point& start) {
  const auto now = StageClock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - start).count();
  start = now;
  return ms;
}

}  // namespace lps::inference

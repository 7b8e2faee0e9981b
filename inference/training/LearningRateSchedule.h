#pragma once
// The paper's schedule: linear warm-up, then the base rate multiplied by 0.1 at each step.

#include <cstdint>
#include <vector>

namespace lps::inference {

struct LearningRateSchedule {
  double base = 0.07;  // paper
  int64_t warmup_iterations = 200;
  double warmup_start_factor = 1.0 / 3.0;
  std::vector<int64_t> milestones;  // iterations at which the rate drops
  double gamma = 0.1;

  double at(int64_t step) const {
    double lr = base;
    for (int64_t m : milestones) {
      if (step >= m) lr *= gamma;
    }
    if (step < warmup_iterations) {
      const double t = static_cast<double>(step) / static_cast<double>(warmup_iterations);
      lr *= warmup_start_factor + (1.0 - warmup_start_factor) * t;
    }
    return lr;
  }
};

}  // namespace lps::inference

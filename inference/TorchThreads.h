#pragma once
// LibTorch's intra-op thread count is one setting for the whole process (every thread that runs
// an operator picks it up), so it is set here, only when it changes, instead of on every call:
// Predictor::load and setOptions, the pseudo-labeller and the trainer ask for their count.
// Batch prediction over several scans gets more from one intra-op thread per scan in flight
// than from two threads per operator (README, "Prediction throughput").

#include <cstddef>

namespace lps::inference {

// How batch prediction spends `threads` CPU threads on `scans` scans.
struct PredictionThreads {
  int scans_in_flight = 1;  // scans predicted at once, one worker each
  int intra_op = 1;         // LibTorch threads per operator
};

// By default one scan in flight per thread with one intra-op thread each, as measured best; with
// fewer scans than threads the spare threads go to the operators. `scans_in_flight` > 0 fixes
// the count (the rest of the threads shared out as intra-op threads).
PredictionThreads splitPredictionThreads(int threads, std::size_t scans, int scans_in_flight = 0);

// Sets the intra-op threads (at least 1) when they differ from the current count.
void useIntraOpThreads(int threads);
int intraOpThreads();

}  // namespace lps::inference

#include "inference/TorchThreads.h"

#include <ATen/Parallel.h>

#include <algorithm>
#include <mutex>

namespace lps::inference {

namespace {
std::mutex& threadsMutex() {
  static std::mutex mutex;
  return mutex;
}
}  // namespace

void useIntraOpThreads(int threads) {
  const int wanted = std::max(1, threads);
  std::lock_guard<std::mutex> lock(threadsMutex());
  if (at::get_num_threads() != wanted) at::set_num_threads(wanted);
}

int intraOpThreads() { return at::get_num_threads(); }

PredictionThreads splitPredictionThreads(int threads, std::size_t scans, int scans_in_flight) {
  const int cpus = std::max(1, threads);
  int in_flight = scans_in_flight > 0 ? std::min(scans_in_flight, cpus) : cpus;
  if (scans > 0 && static_cast<std::size_t>(in_flight) > scans) in_flight = static_cast<int>(scans);
  in_flight = std::max(1, in_flight);
  return {in_flight, std::max(1, cpus / in_flight)};
}

}  // namespace lps::inference

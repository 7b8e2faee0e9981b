#pragma once
// Batch work in two halves: produce(i) runs for i = 0..count-1 on a few worker threads, each
// taking the next index, and consume(i, item) runs on the calling thread strictly in index
// order. So the slow, independent part of scan i+1 (reading, the network, post-processing)
// overlaps with that of scan i, while what the user sees (files, log lines, signals) comes in
// the same order as a plain loop. Memory stays bounded: a worker takes index i only while
// i < consumed + workers + lookahead.
//
// Errors end the run as a plain loop would: the consumer meets the results in order, and the
// first failed produce or consume (lowest index) is returned; nothing after it is consumed.
// Exceptions from either half become internal errors. Cancellation is checked before each
// produce and each consume; a cancelled run consumes nothing more and reports it.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/Result.h"

namespace lps {

struct OrderedPipelineOptions {
  int workers = 1;    // threads calling produce; 1 calls both halves on the calling thread
  int lookahead = 1;  // finished items that may wait for the consumer beyond one per worker
  std::function<bool()> cancelled;  // polled between items; empty: never cancelled
  LPS_SETTER(setWorkers, workers)
  LPS_SETTER(setLookahead, lookahead)
  LPS_SETTER(setCancelled, cancelled)
};

struct OrderedPipelineEnd {
  std::size_t consumed = 0;  // items consumed, 0..count
  bool cancelled = false;
};

namespace detail {

template <class F>
auto callCatching(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::exception& e) {
    return internalError(std::string("unexpected failure: ") + e.what());
  } catch (...) {
    return internalError("unexpected failure (unknown exception)");
  }
}

}  // namespace detail

template <class T>
Result<OrderedPipelineEnd> runOrderedPipeline(
    std::size_t count, const std::function<Result<T>(std::size_t)>& produce,
    const std::function<Status(std::size_t, T&&)>& consume,
    const OrderedPipelineOptions& options = {}) {
  const auto cancelled = [&] { return options.cancelled && options.cancelled(); };
  OrderedPipelineEnd end;
  if (options.workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) {
      if (cancelled()) return OrderedPipelineEnd{i, true};
      Result<T> item = detail::callCatching([&] { return produce(i); });
      if (!item) return item.error();
      Status used = detail::callCatching([&] { return consume(i, std::move(item.value())); });
      if (!used) return used.error();
    }
    return OrderedPipelineEnd{count, false};
  }

  const std::size_t window =
      static_cast<std::size_t>(options.workers) + static_cast<std::size_t>(options.lookahead);
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t next = 0;      // next index a worker takes
  std::size_t consumed = 0;  // items the consumer is done with
  bool stop = false;         // error, cancel or done: workers take nothing more
  std::map<std::size_t, std::optional<Result<T>>> finished;  // nullopt: skipped (cancelled)

  auto work = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      changed.wait(lock, [&] { return stop || next >= count || next < consumed + window; });
      if (stop || next >= count) return;
      const std::size_t i = next++;
      lock.unlock();
      std::optional<Result<T>> item;
      if (!cancelled()) item.emplace(detail::callCatching([&] { return produce(i); }));
      lock.lock();
      finished.emplace(i, std::move(item));
      changed.notify_all();
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(options.workers));
  for (int w = 0; w < options.workers; ++w) threads.emplace_back(work);

  std::optional<Error> failure;
  for (std::size_t i = 0; i < count; ++i) {
    std::optional<Result<T>> item;
    {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait(lock, [&] { return finished.count(i) > 0; });
      item = std::move(finished[i]);
      finished.erase(i);
    }
    if (!item || cancelled()) {
      end.cancelled = true;
    } else if (!*item) {
      failure = item->error();
    } else {
      Status used = detail::callCatching([&] { return consume(i, std::move(item->value())); });
      if (used) {
        end.consumed = i + 1;
      } else {
        failure = used.error();
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    consumed = i + 1;
    if (failure || end.cancelled) stop = true;
    changed.notify_all();
    if (stop) break;
  }
  for (std::thread& t : threads) t.join();
  if (failure) return *failure;
  return end;
}

}  // namespace lps

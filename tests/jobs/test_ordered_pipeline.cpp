// runOrderedPipeline: items consumed once each in index order whatever order the workers finish
// in, at most workers + lookahead items waiting, the first error by index ends the run as a plain
// loop would, exceptions become internal errors, and a cancel stops between two items.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <future>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/jobs/OrderedPipeline.h"

namespace lps {
namespace {

using Produce = std::function<Result<int>(std::size_t)>;
using Consume = std::function<Status(std::size_t, int&&)>;

TEST(OrderedPipeline, ConsumesEveryItemOnceInIndexOrder) {
  for (int workers : {1, 2, 3, 5}) {
    std::vector<std::size_t> order;
    std::vector<int> values;
    const Produce produce = [](std::size_t i) -> Result<int> { return static_cast<int>(i * i); };
    const Consume consume = [&](std::size_t i, int&& v) {
      order.push_back(i);
      values.push_back(v);
      return Status::ok();
    };
    auto end =
        runOrderedPipeline<int>(40, produce, consume, OrderedPipelineOptions().setWorkers(workers));
    ASSERT_TRUE(end) << end.message();
    EXPECT_EQ(end->consumed, 40u);
    EXPECT_FALSE(end->cancelled);
    ASSERT_EQ(order.size(), 40u) << workers << " workers";
    for (std::size_t i = 0; i < 40; ++i) {
      EXPECT_EQ(order[i], i);
      EXPECT_EQ(values[i], static_cast<int>(i * i));
    }
  }
}

TEST(OrderedPipeline, ALaterItemFinishingFirstWaitsForTheEarlierOne) {
  // Item 0 is produced only once item 1 is done: with two workers both run at once, item 1
  // finishes first, and the consumer still gets 0 before 1 (a plain loop would hang here).
  std::promise<void> one_done;
  std::shared_future<void> one_done_future = one_done.get_future().share();
  std::vector<std::size_t> finish_order, consume_order;
  std::mutex mutex;
  const Produce produce = [&](std::size_t i) -> Result<int> {
    if (i == 0) one_done_future.wait();
    std::lock_guard<std::mutex> lock(mutex);
    finish_order.push_back(i);
    if (i == 1) one_done.set_value();
    return static_cast<int>(i);
  };
  const Consume consume = [&](std::size_t i, int&&) {
    consume_order.push_back(i);
    return Status::ok();
  };
  auto end = runOrderedPipeline<int>(4, produce, consume, OrderedPipelineOptions().setWorkers(2));
  ASSERT_TRUE(end);
  ASSERT_EQ(finish_order.size(), 4u);
  EXPECT_EQ(finish_order[0], 1u);  // item 2 may finish before item 0 too
  EXPECT_EQ(consume_order, (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(OrderedPipeline, AtMostWorkersPlusLookaheadItemsAreAheadOfTheConsumer) {
  for (int lookahead : {0, 1, 3}) {
    std::atomic<std::size_t> produced{0};
    std::size_t consumed = 0, most_ahead = 0;
    const Produce produce = [&](std::size_t i) -> Result<int> {
      ++produced;
      return static_cast<int>(i);
    };
    const Consume consume = [&](std::size_t, int&&) {
      // Items produced (or being produced) that the consumer has not had yet.
      most_ahead = std::max(most_ahead, produced.load() - consumed);
      ++consumed;
      return Status::ok();
    };
    auto end = runOrderedPipeline<int>(
        200, produce, consume, OrderedPipelineOptions().setWorkers(2).setLookahead(lookahead));
    ASSERT_TRUE(end);
    EXPECT_EQ(consumed, 200u);
    EXPECT_LE(most_ahead, static_cast<std::size_t>(2 + lookahead)) << "lookahead " << lookahead;
  }
}

TEST(OrderedPipeline, TheFirstFailedItemEndsTheRunAfterTheItemsBeforeIt) {
  for (int workers : {1, 2, 4}) {
    std::vector<std::size_t> consumed;
    const Produce produce = [](std::size_t i) -> Result<int> {
      if (i == 5 || i == 7) return badInput("item " + std::to_string(i) + " is unreadable");
      return static_cast<int>(i);
    };
    const Consume consume = [&](std::size_t i, int&&) {
      consumed.push_back(i);
      return Status::ok();
    };
    auto end =
        runOrderedPipeline<int>(20, produce, consume, OrderedPipelineOptions().setWorkers(workers));
    ASSERT_FALSE(end);
    EXPECT_EQ(end.message(), "item 5 is unreadable") << workers << " workers";
    EXPECT_EQ(end.error().kind, ErrorKind::kBadInput);
    EXPECT_EQ(consumed, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  }
}

TEST(OrderedPipeline, AFailedConsumeStopsTheRun) {
  for (int workers : {1, 2}) {
    std::atomic<std::size_t> produced{0};
    std::size_t consumed = 0;
    const Produce produce = [&](std::size_t i) -> Result<int> {
      ++produced;
      return static_cast<int>(i);
    };
    const Consume consume = [&](std::size_t i, int&&) -> Status {
      if (i == 3) return badInput("disk full writing item 3");
      ++consumed;
      return Status::ok();
    };
    auto end = runOrderedPipeline<int>(100, produce, consume,
                                       OrderedPipelineOptions().setWorkers(workers));
    ASSERT_FALSE(end);
    EXPECT_EQ(end.message(), "disk full writing item 3");
    EXPECT_EQ(consumed, 3u);
    EXPECT_LE(produced.load(), 4u + 2u * static_cast<std::size_t>(workers));  // no runaway work
  }
}

TEST(OrderedPipeline, ExceptionsBecomeInternalErrors) {
  for (int workers : {1, 2}) {
    const Produce produce = [](std::size_t i) -> Result<int> {
      if (i == 2) throw std::runtime_error("out of memory");
      return static_cast<int>(i);
    };
    const Consume consume = [](std::size_t, int&&) { return Status::ok(); };
    auto end =
        runOrderedPipeline<int>(6, produce, consume, OrderedPipelineOptions().setWorkers(workers));
    ASSERT_FALSE(end);
    EXPECT_EQ(end.error().kind, ErrorKind::kInternal);
    EXPECT_NE(end.message().find("out of memory"), std::string::npos) << end.message();
  }
}

TEST(OrderedPipeline, ACancelStopsBeforeTheNextItem) {
  for (int workers : {1, 2, 3}) {
    std::atomic<bool> cancel{false};
    std::vector<std::size_t> consumed;
    const Produce produce = [](std::size_t i) -> Result<int> { return static_cast<int>(i); };
    const Consume consume = [&](std::size_t i, int&&) {
      consumed.push_back(i);
      if (i == 2) cancel = true;
      return Status::ok();
    };
    auto end = runOrderedPipeline<int>(
        50, produce, consume,
        OrderedPipelineOptions().setWorkers(workers).setCancelled([&] { return cancel.load(); }));
    ASSERT_TRUE(end) << end.message();
    EXPECT_TRUE(end->cancelled);
    EXPECT_EQ(end->consumed, 3u);
    EXPECT_EQ(consumed, (std::vector<std::size_t>{0, 1, 2})) << workers << " workers";
  }
}

TEST(OrderedPipeline, NoItemsIsDone) {
  const Produce produce = [](std::size_t) -> Result<int> { return 0; };
  const Consume consume = [](std::size_t, int&&) { return Status::ok(); };
  for (int workers : {1, 2}) {
    auto end =
        runOrderedPipeline<int>(0, produce, consume, OrderedPipelineOptions().setWorkers(workers));
    ASSERT_TRUE(end);
    EXPECT_EQ(end->consumed, 0u);
    EXPECT_FALSE(end->cancelled);
  }
}

}  // namespace
}  // namespace lps

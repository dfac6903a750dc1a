#include "pipeline/bounded_queue.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "pipeline/stage.hpp"

namespace ravon::pipeline {
namespace {

using namespace std::chrono_literals;

TEST(BoundedQueue, DropOldestKeepsTheNewestAndCountsTheDrops) {
  BoundedQueue<int> queue("q", 3, Overflow::kDropOldest);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(queue.push(i));
  EXPECT_EQ(queue.statistics().pushed, 10u);
  EXPECT_EQ(queue.statistics().dropped, 7u);
  EXPECT_EQ(queue.statistics().high_water, 3u);
  queue.close();
  std::vector<int> left;
  while (auto item = queue.pop()) left.push_back(*item);
  EXPECT_EQ(left, (std::vector<int>{7, 8, 9}));
}

TEST(BoundedQueue, DropNewestKeepsTheOldest) {
  BoundedQueue<int> queue("q", 2, Overflow::kDropNewest);
  for (int i = 0; i < 5; ++i) queue.push(i);
  EXPECT_EQ(queue.statistics().dropped, 3u);
  EXPECT_EQ(*queue.pop(), 0);
  EXPECT_EQ(*queue.pop(), 1);
  EXPECT_FALSE(queue.pop_for(10ms));
}

TEST(BoundedQueue, ClosedQueueRefusesPushesAndDrains) {
  BoundedQueue<int> queue("q", 2, Overflow::kBlock);
  queue.push(1);
  queue.close();
  EXPECT_FALSE(queue.push(2));
  EXPECT_EQ(*queue.pop(), 1);
  EXPECT_FALSE(queue.pop());
}

TEST(BoundedQueue, BlockingQueueLosesNothingBetweenAFastProducerAndASlowConsumer) {
  BoundedQueue<int> queue("q", 2, Overflow::kBlock);
  constexpr int kItems = 200;
  std::jthread producer([&] {
    for (int i = 0; i < kItems; ++i) queue.push(i);
    queue.close();
  });
  int expected = 0;
  while (auto item = queue.pop()) {
    EXPECT_EQ(*item, expected++);
    if (expected % 50 == 0) std::this_thread::sleep_for(1ms);
  }
  EXPECT_EQ(expected, kItems);
  EXPECT_EQ(queue.statistics().dropped, 0u);
  EXPECT_LE(queue.statistics().high_water, 2u);
}

TEST(BoundedQueue, CloseWakesABlockedProducer) {
  BoundedQueue<int> queue("q", 1, Overflow::kBlock);
  queue.push(0);
  std::atomic<bool> returned{false};
  bool pushed = true;
  std::jthread producer([&] {
    pushed = queue.push(1);
    returned = true;
  });
  std::this_thread::sleep_for(20ms);
  EXPECT_FALSE(returned.load());
  queue.close();
  producer.join();
  EXPECT_FALSE(pushed);
}

TEST(Stage, EndOfStreamTravelsThroughAChainOfStages) {
  BoundedQueue<int> a("a", 4, Overflow::kBlock), b("b", 4, Overflow::kBlock), c("c", 4, Overflow::kBlock);
  Stage doubler("double", [&](const std::stop_token&) {
    run_transform(a, b, [](int& x) -> std::optional<int> { return 2 * x; });
  });
  Stage odd_only("odd", [&](const std::stop_token&) {
    run_transform(b, c, [](int& x) -> std::optional<int> {
      if (x % 4 == 0) return std::nullopt;
      return x;
    });
  });
  for (int i = 0; i < 10; ++i) a.push(i);
  a.close();
  std::vector<int> out;
  while (auto item = c.pop()) out.push_back(*item);
  EXPECT_EQ(out, (std::vector<int>{2, 6, 10, 14, 18}));
}

}  // namespace
}  // namespace ravon::pipeline

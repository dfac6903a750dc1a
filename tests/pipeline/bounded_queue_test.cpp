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

TEST(BoundedQueue, ItemsKeptWaitForRoomInsteadOfBeingDropped) {
  // Negative items are kept: a held-back burst. The positive ones after it may be dropped, but not the
  // burst's for them.
  BoundedQueue<int> queue("q", 2, Overflow::kDropOldest);
  const auto kept = [](const int& x) { return x < 0; };
  std::thread producer([&] {
    for (int i = -6; i < 0; ++i) EXPECT_TRUE(queue.push(i, kept));
    for (int i = 1; i <= 2; ++i) EXPECT_TRUE(queue.push(i, kept));
    queue.close();
  });
  std::vector<int> out;
  while (auto item = queue.pop()) {
    out.push_back(*item);
    std::this_thread::sleep_for(5ms);
  }
  producer.join();
  EXPECT_EQ(out, (std::vector<int>{-6, -5, -4, -3, -2, -1, 1, 2})) << "the burst and what follows it, whole";
  EXPECT_EQ(queue.statistics().dropped, 0u);
  EXPECT_LE(queue.statistics().high_water, 2u);

  BoundedQueue<int> full("full", 2, Overflow::kDropOldest);
  full.push(1, kept);
  full.push(2, kept);
  full.push(3, kept);
  EXPECT_EQ(full.statistics().dropped, 1u) << "items not kept are dropped as the policy says";
  EXPECT_EQ(full.pop(), 2);
}

TEST(Stage, EndOfStreamTravelsThroughAChainOfStages) {
  BoundedQueue<int> a("a", 4, Overflow::kBlock), b("b", 4, Overflow::kBlock), c("c", 4, Overflow::kBlock);
  Stage doubler("double", [&](const std::stop_token&) {
    while (auto x = a.pop()) b.push(2 * *x);
    b.close();
  });
  Stage odd_only("odd", [&](const std::stop_token&) {
    while (auto x = b.pop()) {
      if (*x % 4 != 0) c.push(*x);
    }
    c.close();
  });
  for (int i = 0; i < 10; ++i) a.push(i);
  a.close();
  std::vector<int> out;
  while (auto item = c.pop()) out.push_back(*item);
  EXPECT_EQ(out, (std::vector<int>{2, 6, 10, 14, 18}));
}

}  // namespace
}  // namespace ravon::pipeline

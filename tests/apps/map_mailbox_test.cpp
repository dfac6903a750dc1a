#include "map_mailbox.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace ravon::apps {
namespace {

void post(MapMailbox& mailbox, std::uint64_t index) {
  mailbox.post([index](MapRequest& slot) { slot.index = index; });
}

TEST(MapMailbox, LiveTheLatestFrameWinsAndTheReplacedAreCounted) {
  MapMailbox mailbox(false);
  post(mailbox, 1);
  post(mailbox, 2);
  post(mailbox, 3);
  MapRequest taken;
  ASSERT_TRUE(mailbox.take(taken));
  EXPECT_EQ(taken.index, 3u);
  EXPECT_EQ(mailbox.replaced(), 2u);
  mailbox.close();
  EXPECT_FALSE(mailbox.take(taken));
}

TEST(MapMailbox, LosslessPostingWaitsUntilTheLastFrameWasTaken) {
  MapMailbox mailbox(true);
  post(mailbox, 1);
  std::atomic<bool> second_posted = false;
  std::jthread producer([&] {
    post(mailbox, 2);
    second_posted = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(second_posted) << "the second frame went in before the first was taken";
  MapRequest taken;
  ASSERT_TRUE(mailbox.take(taken));
  EXPECT_EQ(taken.index, 1u);
  ASSERT_TRUE(mailbox.take(taken));
  EXPECT_EQ(taken.index, 2u);
  producer.join();
  EXPECT_TRUE(second_posted);
  EXPECT_EQ(mailbox.replaced(), 0u);
}

TEST(MapMailbox, TheLastFramePostedBeforeCloseIsStillHandedOut) {
  MapMailbox mailbox(true);
  post(mailbox, 7);
  mailbox.close();
  MapRequest taken;
  ASSERT_TRUE(mailbox.take(taken));
  EXPECT_EQ(taken.index, 7u);
  EXPECT_FALSE(mailbox.take(taken));
}

}  // namespace
}  // namespace ravon::apps

#include "drivers/aravis/frame_pairer.hpp"

#include <gtest/gtest.h>

namespace ravon::aravis {
namespace {

hal::CameraFrame frame_at(std::uint64_t device_ns, std::int64_t host_ns = 0) {
  hal::CameraFrame frame;
  frame.stamps.device = hal::DeviceTime{device_ns, 1'000'000'000, 64};
  frame.stamps.host_arrival = hal::HostTime{host_ns};
  frame.frame_id = device_ns;
  return frame;
}

PairingConfig config(std::chrono::nanoseconds tolerance = std::chrono::milliseconds(2)) {
  PairingConfig pairing;
  pairing.tolerance = tolerance;
  return pairing;
}

constexpr std::uint64_t kPeriod = 33'000'000;

TEST(FramePairer, PairsFramesWithinTheToleranceInOrder) {
  FramePairer pairer(config());
  for (std::uint64_t i = 0; i < 3; ++i) {
    pairer.push(Side::kLeft, frame_at(i * kPeriod));
    pairer.push(Side::kRight, frame_at(i * kPeriod + 1'500'000));
    auto pair = pairer.pop();
    ASSERT_TRUE(pair.has_value());
    EXPECT_EQ(pair->left.stamps.device.ticks, i * kPeriod);
    EXPECT_EQ(pair->right.stamps.device.ticks, i * kPeriod + 1'500'000);
    EXPECT_EQ(pair->sequence, i);
  }
  EXPECT_EQ(pairer.statistics().pairs, 3u);
  EXPECT_EQ(pairer.statistics().unmatched_left + pairer.statistics().unmatched_right, 0u);
}

TEST(FramePairer, WaitsForThePartnerBeforePairing) {
  FramePairer pairer(config());
  pairer.push(Side::kLeft, frame_at(kPeriod));
  EXPECT_FALSE(pairer.pop().has_value());
  pairer.push(Side::kRight, frame_at(kPeriod));
  EXPECT_TRUE(pairer.pop().has_value());
}

TEST(FramePairer, DropsAFrameWhosePartnerWasLostAndNeverPairsAcrossTheGap) {
  FramePairer pairer(config());
  // Right frame 1 is lost: left 1 must not pair with right 2.
  pairer.push(Side::kLeft, frame_at(0));
  pairer.push(Side::kRight, frame_at(0));
  ASSERT_TRUE(pairer.pop().has_value());
  pairer.push(Side::kLeft, frame_at(kPeriod));
  pairer.push(Side::kLeft, frame_at(2 * kPeriod));
  pairer.push(Side::kRight, frame_at(2 * kPeriod));
  auto pair = pairer.pop();
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->left.stamps.device.ticks, 2 * kPeriod);
  EXPECT_EQ(pair->right.stamps.device.ticks, 2 * kPeriod);
  EXPECT_EQ(pairer.statistics().unmatched_left, 1u);
  EXPECT_EQ(pairer.statistics().unmatched_right, 0u);
}

TEST(FramePairer, FramesJustOutsideTheToleranceDoNotPair) {
  FramePairer pairer(config(std::chrono::milliseconds(2)));
  pairer.push(Side::kLeft, frame_at(10'000'000));
  pairer.push(Side::kRight, frame_at(12'000'001));
  EXPECT_FALSE(pairer.pop().has_value());
  EXPECT_EQ(pairer.statistics().unmatched_left, 1u);
}

TEST(FramePairer, BoundsTheFramesWaitingForAPartner) {
  PairingConfig pairing = config();
  pairing.max_pending = 3;
  FramePairer pairer(pairing);
  for (std::uint64_t i = 0; i < 10; ++i) pairer.push(Side::kLeft, frame_at(i * kPeriod));
  EXPECT_EQ(pairer.statistics().unmatched_left, 7u);
  pairer.push(Side::kRight, frame_at(9 * kPeriod));
  auto pair = pairer.pop();
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->left.stamps.device.ticks, 9 * kPeriod);
  EXPECT_EQ(pairer.statistics().unmatched_left, 9u);
}

TEST(FramePairer, ResetForgetsOneSide) {
  FramePairer pairer(config());
  pairer.push(Side::kRight, frame_at(kPeriod));
  pairer.reset(Side::kRight);
  EXPECT_EQ(pairer.statistics().unmatched_right, 1u);
  pairer.push(Side::kLeft, frame_at(kPeriod));
  EXPECT_FALSE(pairer.pop().has_value());
}

TEST(FramePairer, PairsByHostArrivalWhenAskedTo) {
  PairingConfig pairing = config();
  pairing.clock = PairingClock::kHostArrival;
  FramePairer pairer(pairing);
  // Device clocks far apart (unsynchronised cameras), arrivals 1 ms apart.
  pairer.push(Side::kLeft, frame_at(5, 1'000'000'000));
  pairer.push(Side::kRight, frame_at(900'000'000'000, 1'001'000'000));
  EXPECT_TRUE(pairer.pop().has_value());
}

TEST(FramePairer, ConvertsTicksToNanoseconds) {
  hal::CameraFrame frame;
  frame.stamps.device = hal::DeviceTime{3'000'000'123, 1'000'000, 64};  // microsecond ticks
  EXPECT_EQ(pairing_time_ns(frame, PairingClock::kDevice), 3'000'000'123'000);
}

}  // namespace
}  // namespace ravon::aravis

#include "timesync/system_clock_step_detector.hpp"

#include <gtest/gtest.h>

#include "time_units.hpp"

namespace ravon::timesync {
namespace {

using testing::kMs;

TEST(SystemClockStepDetector, TellsAStepFromASlew) {
  ClockStepSignal signal;
  SystemClockStepDetector detector(10 * kMs, &signal);
  std::int64_t realtime = 1'000'000 * kMs;
  std::int64_t monotonic = 5'000 * kMs;
  EXPECT_FALSE(detector.observe(realtime, monotonic));
  // A slew: realtime gains 5 ms per 100 ms reading interval, below the threshold each time.
  for (int i = 0; i < 10; ++i) {
    realtime += 105 * kMs;
    monotonic += 100 * kMs;
    EXPECT_FALSE(detector.observe(realtime, monotonic));
  }
  EXPECT_EQ(signal.steps(), 0u);
  // A step back by 2 s.
  realtime += 100 * kMs - 2'000 * kMs;
  monotonic += 100 * kMs;
  const auto step = detector.observe(realtime, monotonic);
  ASSERT_TRUE(step);
  EXPECT_EQ(*step, -2'000 * kMs);
  EXPECT_EQ(signal.steps(), 1u);
  EXPECT_EQ(detector.steps(), 1u);
}

TEST(SystemClockStepDetector, SeesNoStepOnAQuietClock) {
  SystemClockStepDetector detector(50 * kMs);
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(detector.check());
}

}  // namespace
}  // namespace ravon::timesync

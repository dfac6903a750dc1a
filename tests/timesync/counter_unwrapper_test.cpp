#include "timesync/counter_unwrapper.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace ravon::timesync {
namespace {

TEST(CounterUnwrapper, CarriesA32BitCounterAcrossItsWrap) {
  CounterUnwrapper unwrapper;
  const std::uint64_t near_end = 0xFFFF'FFF0ULL;
  EXPECT_EQ(unwrapper.unwrap({near_end, 1'000'000, 32}), 0);
  EXPECT_EQ(unwrapper.unwrap({0xFFFF'FFFFULL, 1'000'000, 32}), 15);
  EXPECT_EQ(unwrapper.unwrap({5, 1'000'000, 32}), 21);
  EXPECT_EQ(unwrapper.unwrap({1000, 1'000'000, 32}), 1016);
}

TEST(CounterUnwrapper, ReadsALargeStepAsAStepBack) {
  CounterUnwrapper unwrapper;
  unwrapper.unwrap({2'000'000'000ULL, 1'000'000, 32});
  EXPECT_EQ(unwrapper.unwrap({1'000, 1'000'000, 32}), 1'000 - 2'000'000'000LL);
}

TEST(CounterUnwrapper, HandlesA64BitNanosecondCounterAtItsEnd) {
  CounterUnwrapper unwrapper;
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  unwrapper.unwrap({max - 10, 1'000'000'000, 64});
  EXPECT_EQ(unwrapper.unwrap({4, 1'000'000'000, 64}), 15);
}

TEST(CounterUnwrapper, ConvertsTicksToNanosecondsWithoutOverflow) {
  EXPECT_EQ(ticks_to_ns(1'500'000, 1'000'000), 1'500'000'000);
  EXPECT_EQ(ticks_to_ns(-3, 1'000'000), -3'000);
  EXPECT_EQ(ticks_to_ns(125'000'000'000'000LL, 125'000'000), 1'000'000'000'000'000LL);
  EXPECT_EQ(ticks_to_ns(1, 3), 333'333'333);
}

}  // namespace
}  // namespace ravon::timesync

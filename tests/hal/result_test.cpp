#include "hal/result.hpp"

#include <gtest/gtest.h>

#include "hal/can.hpp"

namespace ravon::hal {
namespace {

Result<int> half(int value) {
  if (value % 2 != 0) return make_error(ErrorCode::kInvalidData, "odd value " + std::to_string(value));
  return value / 2;
}

TEST(Result, CarriesValueOrTypedError) {
  ASSERT_TRUE(half(8));
  EXPECT_EQ(*half(8), 4);
  auto odd = half(3);
  ASSERT_FALSE(odd);
  EXPECT_EQ(odd.error().code, ErrorCode::kInvalidData);
  EXPECT_EQ(odd.error().message, "odd value 3");
  EXPECT_STREQ(to_string(odd.error().code), "invalid data");
}

TEST(Names, EveryBusStateAndStampSourceHasAName) {
  EXPECT_STREQ(to_string(BusState::kBusOff), "bus-off");
  EXPECT_STREQ(to_string(BusState::kErrorPassive), "error-passive");
  EXPECT_STREQ(to_string(StampSource::kKernel), "kernel");
}

}  // namespace
}  // namespace ravon::hal

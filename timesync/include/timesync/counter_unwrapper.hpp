#pragma once
// Extends a device counter that wraps after `counter_bits` bits (a 32-bit microsecond counter wraps after
// 71.6 minutes) into a continuous signed tick count, relative to the first tick seen.
#include <cstdint>

#include "hal/time.hpp"

namespace ravon::timesync {

class CounterUnwrapper {
 public:
  // Ticks since the first counter value seen. A step of more than half the counter's range is read as a
  // step backwards (a counter that went back, e.g. a device reset), never as an almost-full wrap.
  std::int64_t unwrap(const hal::DeviceTime& time);
  // Forget the history: the next counter value becomes tick 0.
  void restart() { started_ = false; }
  bool started() const { return started_; }

 private:
  bool started_ = false;
  std::uint64_t last_raw_ = 0;
  std::int64_t extended_ = 0;
};

// Converts a signed tick count into nanoseconds without overflowing the intermediate product.
// Requires 0 < ticks_per_second <= kMaxTicksPerSecond.
std::int64_t ticks_to_ns(std::int64_t ticks, std::uint64_t ticks_per_second);
inline constexpr std::uint64_t kMaxTicksPerSecond = 10'000'000'000ULL;

}  // namespace ravon::timesync

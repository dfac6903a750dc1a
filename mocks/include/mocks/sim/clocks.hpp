#pragma once
// Simulated device clocks. True time is nanoseconds since the scenario start; a device counter reads
// offset + true_time * (1 + skew) in its own ticks (possibly wrapping), and the host clock reads
// host_epoch + true_time exactly (the host clock is the reference the stack maps onto).
#include <cstdint>

#include "hal/time.hpp"

namespace ravon::mocks::sim {

struct DeviceClock {
  std::uint64_t offset_ticks = 0;  // counter reading at true time 0 (before wrapping)
  double skew_ppm = 0;
  std::uint64_t ticks_per_second = 1'000'000'000;
  std::uint8_t counter_bits = 64;

  // The counter without wrapping, rounded to whole ticks.
  std::uint64_t unwrapped_ticks(std::int64_t true_ns) const;
  // The true time (ns) at which the unwrapped counter reads `ticks`.
  double true_ns_at(std::uint64_t unwrapped) const;
  // What the device reports: the counter wrapped to counter_bits.
  hal::DeviceTime device_time(std::int64_t true_ns) const;
  hal::DeviceTime wrap(std::uint64_t unwrapped) const;
};

}  // namespace ravon::mocks::sim

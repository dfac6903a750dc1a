#pragma once
// Three clocks, kept apart on purpose (DESIGN.md step 9):
//  - DeviceTime: the device's own counter, raw (it may wrap, reset or drift);
//  - HostTime: when the host saw the data arrive, on the host's system clock (CLOCK_REALTIME);
//  - SystemTime: the device time mapped onto system time by timesync.
#include <cstdint>
#include <optional>

namespace ravon::hal {

struct DeviceTime {
  std::uint64_t ticks = 0;
  std::uint64_t ticks_per_second = 1'000'000'000;  // ns counters by default
  // Bits the counter has before it wraps (64 for a nanosecond clock, 32 for a wrapping us counter).
  std::uint8_t counter_bits = 64;

  friend bool operator==(const DeviceTime&, const DeviceTime&) = default;
};

struct HostTime {
  std::int64_t ns = 0;  // CLOCK_REALTIME, nanoseconds since the epoch
  friend auto operator<=>(const HostTime&, const HostTime&) = default;
};

struct SystemTime {
  std::int64_t ns = 0;  // CLOCK_REALTIME, nanoseconds since the epoch
  friend auto operator<=>(const SystemTime&, const SystemTime&) = default;
};

struct Stamps {
  DeviceTime device;
  HostTime host_arrival;
  std::optional<SystemTime> system;  // set once a clock mapper has mapped `device`
};

}  // namespace ravon::hal

#include "mocks/sim/clocks.hpp"

#include <cmath>

namespace ravon::mocks::sim {

std::uint64_t DeviceClock::unwrapped_ticks(std::int64_t true_ns) const {
  const double ticks =
      static_cast<double>(true_ns) * 1e-9 * (1.0 + skew_ppm * 1e-6) * static_cast<double>(ticks_per_second);
  return offset_ticks + static_cast<std::uint64_t>(std::llround(ticks));
}

double DeviceClock::true_ns_at(std::uint64_t unwrapped) const {
  const double elapsed_ticks = static_cast<double>(static_cast<std::int64_t>(unwrapped - offset_ticks));
  return elapsed_ticks / static_cast<double>(ticks_per_second) / (1.0 + skew_ppm * 1e-6) * 1e9;
}

hal::DeviceTime DeviceClock::wrap(std::uint64_t unwrapped) const {
  const std::uint64_t mask = counter_bits >= 64 ? ~0ull : ((1ull << counter_bits) - 1);
  return {unwrapped & mask, ticks_per_second, counter_bits};
}

hal::DeviceTime DeviceClock::device_time(std::int64_t true_ns) const {
  return wrap(unwrapped_ticks(true_ns));
}

}  // namespace ravon::mocks::sim

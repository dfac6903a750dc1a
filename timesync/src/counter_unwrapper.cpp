#include "timesync/counter_unwrapper.hpp"

namespace ravon::timesync {

std::int64_t CounterUnwrapper::unwrap(const hal::DeviceTime& time) {
  const std::uint64_t mask = time.counter_bits >= 64 ? ~0ULL : (1ULL << time.counter_bits) - 1;
  const std::uint64_t raw = time.ticks & mask;
  if (!started_) {
    started_ = true;
    last_raw_ = raw;
    extended_ = 0;
    return extended_;
  }
  const std::uint64_t forward = (raw - last_raw_) & mask;
  const std::uint64_t half_range = mask / 2 + 1;
  if (forward < half_range) {
    extended_ += static_cast<std::int64_t>(forward);
  } else {
    const std::uint64_t backward = (last_raw_ - raw) & mask;
    extended_ -= static_cast<std::int64_t>(backward);
  }
  last_raw_ = raw;
  return extended_;
}

std::int64_t ticks_to_ns(std::int64_t ticks, std::uint64_t ticks_per_second) {
  constexpr std::uint64_t kNsPerSecond = 1'000'000'000ULL;
  const bool negative = ticks < 0;
  const std::uint64_t magnitude =
      negative ? static_cast<std::uint64_t>(-(ticks + 1)) + 1 : static_cast<std::uint64_t>(ticks);
  const std::uint64_t whole_seconds = magnitude / ticks_per_second;
  const std::uint64_t remainder = magnitude % ticks_per_second;
  const std::uint64_t ns = whole_seconds * kNsPerSecond + remainder * kNsPerSecond / ticks_per_second;
  return negative ? -static_cast<std::int64_t>(ns) : static_cast<std::int64_t>(ns);
}

}  // namespace ravon::timesync

#pragma once
#include <ctime>

#include "hal/time.hpp"

namespace ravon::drivers::dds {

// Now on the host's system clock (CLOCK_REALTIME), the clock of hal::HostTime.
inline hal::HostTime host_now() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return hal::HostTime{static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec};
}

}  // namespace ravon::drivers::dds

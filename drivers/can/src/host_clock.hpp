#pragma once
#include <ctime>

#include "hal/time.hpp"

namespace ravon::drivers::can {

inline hal::HostTime host_now() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return {.ns = static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec};
}

}  // namespace ravon::drivers::can

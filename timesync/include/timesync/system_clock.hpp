#pragma once
#include "hal/time.hpp"

namespace ravon::timesync {

// Now on the system clock (CLOCK_REALTIME), the clock every mapped stamp is on.
hal::SystemTime system_now();

}  // namespace ravon::timesync

#include "timesync/system_clock.hpp"

#include <chrono>

namespace ravon::timesync {

hal::SystemTime system_now() {
  return hal::SystemTime{std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::system_clock::now().time_since_epoch())
                             .count()};
}

}  // namespace ravon::timesync

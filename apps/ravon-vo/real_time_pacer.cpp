#include "real_time_pacer.hpp"

#include <algorithm>
#include <thread>

#include "pipeline/stop_signal.hpp"

namespace ravon::apps {

void RealTimePacer::wait(std::int64_t stamp_ns) {
  using Clock = std::chrono::steady_clock;
  if (!first_stamp_ns_) {
    first_stamp_ns_ = stamp_ns;
    first_due_ = Clock::now();
    return;
  }
  const Clock::time_point due = first_due_ + std::chrono::nanoseconds(stamp_ns - *first_stamp_ns_);
  // In slices, so that a stop request is seen however far apart a dataset's stamps are.
  constexpr auto kSlice = std::chrono::milliseconds(50);
  for (auto now = Clock::now(); now < due && !pipeline::stop_requested(); now = Clock::now()) {
    std::this_thread::sleep_for(std::min<Clock::duration>(due - now, kSlice));
  }
}

}  // namespace ravon::apps

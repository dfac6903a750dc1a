#include "timesync/system_clock_step_detector.hpp"

#include <time.h>

namespace ravon::timesync {
namespace {

std::int64_t read_ns(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

std::optional<std::int64_t> SystemClockStepDetector::observe(std::int64_t realtime_ns,
                                                             std::int64_t monotonic_ns) {
  const std::int64_t distance = realtime_ns - monotonic_ns;
  std::optional<std::int64_t> step;
  if (last_distance_ &&
      (distance - *last_distance_ > threshold_ns_ || *last_distance_ - distance > threshold_ns_)) {
    step = distance - *last_distance_;
    ++steps_;
    if (signal_ != nullptr) signal_->raise();
  }
  last_distance_ = distance;
  return step;
}

std::optional<std::int64_t> SystemClockStepDetector::check() {
  // Realtime read between two monotonic reads, against their midpoint, to keep preemption out of the
  // distance.
  const std::int64_t before = read_ns(CLOCK_MONOTONIC);
  const std::int64_t realtime = read_ns(CLOCK_REALTIME);
  const std::int64_t after = read_ns(CLOCK_MONOTONIC);
  return observe(realtime, before + (after - before) / 2);
}

}  // namespace ravon::timesync

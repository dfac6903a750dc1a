#include "timesync/system_clock_step_detector.hpp"

#include <time.h>

#include <limits>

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
  // Realtime read between two monotonic reads, against their midpoint. A preemption inside the bracket
  // would blur the distance by up to half its width, so the narrowest of a few brackets is used.
  constexpr int kTries = 4;
  std::int64_t best_width = std::numeric_limits<std::int64_t>::max();
  std::int64_t best_realtime = 0;
  std::int64_t best_monotonic = 0;
  for (int i = 0; i < kTries; ++i) {
    const std::int64_t before = read_ns(CLOCK_MONOTONIC);
    const std::int64_t realtime = read_ns(CLOCK_REALTIME);
    const std::int64_t after = read_ns(CLOCK_MONOTONIC);
    if (after - before < best_width) {
      best_width = after - before;
      best_realtime = realtime;
      best_monotonic = before + (after - before) / 2;
    }
  }
  return observe(best_realtime, best_monotonic);
}

}  // namespace ravon::timesync

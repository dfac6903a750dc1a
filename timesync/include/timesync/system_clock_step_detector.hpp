#pragma once
// Detects a step of the system clock (CLOCK_REALTIME) by watching its distance to CLOCK_MONOTONIC, which
// never steps. A slew (chrony's normal correction) moves that distance slowly; a step moves it at once.
// Each detected step raises the ClockStepSignal, and every ClockMapper that follows it re-anchors.
#include <cstdint>
#include <optional>

#include "timesync/clock_step_signal.hpp"

namespace ravon::timesync {

class SystemClockStepDetector {
 public:
  // A change of realtime - monotonic by more than threshold_ns between two readings is a step. Slewing moves
  // it by at most chrony's maxslewrate (83 ms/s) times the reading interval: read often enough to stay below.
  explicit SystemClockStepDetector(std::int64_t threshold_ns, ClockStepSignal* signal = nullptr)
      : threshold_ns_(threshold_ns), signal_(signal) {}

  // One reading; returns the step in ns (positive: the system clock jumped forward) when there was one.
  std::optional<std::int64_t> observe(std::int64_t realtime_ns, std::int64_t monotonic_ns);
  // Reads both clocks now.
  std::optional<std::int64_t> check();

  std::uint64_t steps() const { return steps_; }

 private:
  std::int64_t threshold_ns_;
  ClockStepSignal* signal_;
  std::optional<std::int64_t> last_distance_;
  std::uint64_t steps_ = 0;
};

}  // namespace ravon::timesync

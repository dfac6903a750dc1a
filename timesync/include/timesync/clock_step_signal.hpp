#pragma once
// A count of system-clock steps, raised by whoever watches the system clock (SystemClockStepDetector's
// owner) and read by every ClockMapper on its own thread. Lock-free: raising never waits for a mapper.
#include <atomic>
#include <cstdint>

namespace ravon::timesync {

class ClockStepSignal {
 public:
  void raise() { steps_.fetch_add(1, std::memory_order_release); }
  std::uint64_t steps() const { return steps_.load(std::memory_order_acquire); }

 private:
  std::atomic<std::uint64_t> steps_{0};
};

}  // namespace ravon::timesync

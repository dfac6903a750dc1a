#pragma once
// Plays a finite source's frames in real time: each frame is handed on when its own stamp comes due, counted
// from the first frame's. For odometry that comes in real time from another process, which a source
// running ahead would only wait for in the pipeline's queues, counted as latency.
#include <chrono>
#include <cstdint>
#include <optional>

namespace ravon::apps {

class RealTimePacer {
 public:
  // Returns when the frame stamped `stamp_ns` is due, or earlier on a stop request.
  void wait(std::int64_t stamp_ns);

 private:
  std::optional<std::int64_t> first_stamp_ns_;
  std::chrono::steady_clock::time_point first_due_;
};

}  // namespace ravon::apps

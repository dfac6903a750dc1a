#pragma once
// Pairs left and right frames by time stamp, within a tolerance. A frame whose partner was lost is
// dropped and counted when a newer frame from the other side shows that no partner can come; a pair is
// never made across such a gap. Not thread-safe: the driver's pairing thread owns one.
#include <cstdint>
#include <optional>
#include <vector>

#include "drivers/aravis/rig_config.hpp"
#include "drivers/aravis/statistics.hpp"
#include "hal/stereo_frame.hpp"

namespace ravon::aravis {

// A frame's time on the pairing clock, in nanoseconds.
std::int64_t pairing_time_ns(const hal::CameraFrame& frame, PairingClock clock);

class FramePairer {
 public:
  explicit FramePairer(PairingConfig config);

  void push(Side side, hal::CameraFrame frame);
  // The next pair, when both sides hold frames that match.
  std::optional<hal::StereoFrame> pop();
  // Forgets one side's waiting frames (counted as unmatched), e.g. when its camera restarts streaming.
  void reset(Side side);

  const PairingStatistics& statistics() const { return statistics_; }

 private:
  // A fixed-capacity FIFO: no allocation per frame.
  class Pending {
   public:
    explicit Pending(int capacity);
    bool empty() const { return count_ == 0; }
    bool full() const { return count_ == slots_.size(); }
    hal::CameraFrame& front() { return slots_[head_]; }
    void push(hal::CameraFrame frame);
    hal::CameraFrame take_front();

   private:
    std::vector<hal::CameraFrame> slots_;
    std::size_t head_ = 0;
    std::size_t count_ = 0;
  };

  Pending& pending(Side side) { return side == Side::kLeft ? left_ : right_; }
  void drop_front(Side side);

  PairingConfig config_;
  Pending left_;
  Pending right_;
  PairingStatistics statistics_;
  std::uint64_t next_sequence_ = 0;
};

}  // namespace ravon::aravis

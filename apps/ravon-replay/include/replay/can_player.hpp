#pragma once
// Plays recorded CAN frames with their original timing: frame i is handed to the sink when the wall clock
// has advanced (received_i - received_0) / speed since play() began. The sink runs on the player's thread.
#include <atomic>
#include <chrono>
#include <functional>
#include <span>
#include <thread>
#include <vector>

#include "hal/can.hpp"
#include "hal/result.hpp"

namespace ravon::replay {

struct CanPlayStatistics {
  std::uint64_t sent = 0;
  std::uint64_t failed = 0;      // the sink refused the frame
  std::int64_t max_late_ns = 0;  // how much later than due the sink got a frame, at worst
};

using CanSink = std::function<hal::Status(const hal::CanFrame&)>;

class CanPlayer {
 public:
  // speed 2.0 plays twice as fast as recorded; 0 plays as fast as the sink takes the frames.
  CanPlayer(std::vector<hal::CanFrame> frames, double speed, CanSink sink);
  ~CanPlayer();
  CanPlayer(const CanPlayer&) = delete;
  CanPlayer& operator=(const CanPlayer&) = delete;

  // Starts playing at `start` (a shared start lets the images and the frames begin together).
  void play(std::chrono::steady_clock::time_point start);
  void stop();
  bool finished() const { return finished_; }
  void wait();
  // Valid once finished() or after stop().
  const CanPlayStatistics& statistics() const { return statistics_; }

 private:
  void run(std::chrono::steady_clock::time_point start);

  std::vector<hal::CanFrame> frames_;
  double speed_;
  CanSink sink_;
  CanPlayStatistics statistics_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> finished_{false};
  std::thread thread_;
};

}  // namespace ravon::replay

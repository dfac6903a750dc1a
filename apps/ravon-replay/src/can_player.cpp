#include "replay/can_player.hpp"

#include <algorithm>

namespace ravon::replay {

CanPlayer::CanPlayer(std::vector<hal::CanFrame> frames, double speed, CanSink sink)
    : frames_(std::move(frames)), speed_(speed), sink_(std::move(sink)) {}

CanPlayer::~CanPlayer() {
  stop();
}

void CanPlayer::play(std::chrono::steady_clock::time_point start) {
  stop();
  stop_ = false;
  finished_ = false;
  statistics_ = {};
  thread_ = std::thread([this, start] { run(start); });
}

void CanPlayer::stop() {
  stop_ = true;
  wait();
}

void CanPlayer::wait() {
  if (thread_.joinable()) thread_.join();
}

void CanPlayer::run(std::chrono::steady_clock::time_point start) {
  using Clock = std::chrono::steady_clock;
  const std::int64_t first_ns = frames_.empty() ? 0 : frames_.front().received.ns;
  for (const hal::CanFrame& frame : frames_) {
    if (stop_) break;
    if (speed_ > 0) {
      const auto offset = std::chrono::nanoseconds(
          static_cast<std::int64_t>(static_cast<double>(frame.received.ns - first_ns) / speed_));
      const Clock::time_point due = start + offset;
      // Sleep in short steps so that stop() is never kept waiting long.
      while (!stop_ && Clock::now() + std::chrono::milliseconds(20) < due) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      std::this_thread::sleep_until(due);
      const std::int64_t late =
          std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - due).count();
      statistics_.max_late_ns = std::max(statistics_.max_late_ns, late);
    }
    if (sink_(frame)) {
      ++statistics_.sent;
    } else {
      ++statistics_.failed;
    }
  }
  finished_ = true;
}

}  // namespace ravon::replay

#include "drivers/aravis/frame_pairer.hpp"

#include <algorithm>
#include <utility>

namespace ravon::aravis {

std::int64_t pairing_time_ns(const hal::CameraFrame& frame, PairingClock clock) {
  if (clock == PairingClock::kHostArrival) return frame.stamps.host_arrival.ns;
  const hal::DeviceTime& device = frame.stamps.device;
  if (device.ticks_per_second == 1'000'000'000 || device.ticks_per_second == 0) {
    return static_cast<std::int64_t>(device.ticks);
  }
  const std::uint64_t seconds = device.ticks / device.ticks_per_second;
  const std::uint64_t rest = device.ticks % device.ticks_per_second;
  return static_cast<std::int64_t>(seconds * 1'000'000'000u +
                                   rest * 1'000'000'000u / device.ticks_per_second);
}

FramePairer::Pending::Pending(int capacity) : slots_(static_cast<std::size_t>(std::max(capacity, 1))) {}

void FramePairer::Pending::push(hal::CameraFrame frame) {
  slots_[(head_ + count_) % slots_.size()] = std::move(frame);
  ++count_;
}

hal::CameraFrame FramePairer::Pending::take_front() {
  hal::CameraFrame frame = std::move(slots_[head_]);
  slots_[head_] = hal::CameraFrame{};
  head_ = (head_ + 1) % slots_.size();
  --count_;
  return frame;
}

FramePairer::FramePairer(PairingConfig config)
    : config_(config), left_(config.max_pending), right_(config.max_pending) {}

void FramePairer::drop_front(Side side) {
  pending(side).take_front();
  ++(side == Side::kLeft ? statistics_.unmatched_left : statistics_.unmatched_right);
}

void FramePairer::push(Side side, hal::CameraFrame frame) {
  if (pending(side).full()) drop_front(side);
  pending(side).push(std::move(frame));
}

std::optional<hal::StereoFrame> FramePairer::pop() {
  const std::int64_t tolerance = config_.tolerance.count();
  while (!left_.empty() && !right_.empty()) {
    const std::int64_t left_time = pairing_time_ns(left_.front(), config_.clock);
    const std::int64_t right_time = pairing_time_ns(right_.front(), config_.clock);
    const std::int64_t difference = left_time - right_time;
    if (difference > tolerance) {
      drop_front(Side::kRight);  // the right frame is older than any left frame still to come
    } else if (-difference > tolerance) {
      drop_front(Side::kLeft);
    } else {
      hal::StereoFrame pair;
      pair.left = left_.take_front();
      pair.right = right_.take_front();
      pair.sequence = next_sequence_++;
      ++statistics_.pairs;
      return pair;
    }
  }
  return std::nullopt;
}

void FramePairer::reset(Side side) {
  while (!pending(side).empty()) drop_front(side);
}

}  // namespace ravon::aravis

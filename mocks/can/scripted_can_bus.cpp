#include "mocks/can/scripted_can_bus.hpp"

#include <random>

namespace ravon::mocks::can {

ScriptedCanBus::ScriptedCanBus(std::size_t queue_capacity) : queue_capacity_(queue_capacity) {}

void ScriptedCanBus::append(Step step) {
  {
    std::scoped_lock lock(mutex_);
    if (std::holds_alternative<hal::CanFrame>(step)) {
      if (queued_frames_ >= queue_capacity_) {
        ++statistics_.drops;
        return;
      }
      ++queued_frames_;
    }
    script_.push_back(std::move(step));
  }
  changed_.notify_all();
}

void ScriptedCanBus::push_frame(const hal::CanFrame& frame) {
  append(frame);
}

void ScriptedCanBus::push_burst(std::span<const hal::CanFrame> frames) {
  for (const auto& frame : frames) append(frame);
}

void ScriptedCanBus::push_garbage(std::size_t count, std::uint32_t seed, hal::HostTime received) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<std::uint32_t> id(0, 0x7FF);
  std::uniform_int_distribution<int> length(0, 8);
  std::uniform_int_distribution<int> byte(0, 255);
  for (std::size_t i = 0; i < count; ++i) {
    hal::CanFrame frame;
    frame.id = id(random);
    frame.length = static_cast<std::uint8_t>(length(random));
    for (std::size_t b = 0; b < frame.length; ++b) frame.data[b] = static_cast<std::uint8_t>(byte(random));
    frame.received = received;
    append(frame);
  }
}

void ScriptedCanBus::push_gap() {
  append(Gap{});
}

void ScriptedCanBus::push_state(hal::BusState state) {
  append(state);
}

void ScriptedCanBus::finish() {
  {
    std::scoped_lock lock(mutex_);
    finished_ = true;
  }
  changed_.notify_all();
}

hal::Status ScriptedCanBus::start() {
  {
    std::scoped_lock lock(mutex_);
    running_ = true;
  }
  changed_.notify_all();
  return {};
}

void ScriptedCanBus::stop() {
  {
    std::scoped_lock lock(mutex_);
    running_ = false;
  }
  changed_.notify_all();
}

hal::Result<hal::CanFrame> ScriptedCanBus::receive(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (!running_) return hal::make_error(hal::ErrorCode::kStopped, "scripted CAN bus: not started");
    if (script_.empty()) {
      if (finished_) return hal::make_error(hal::ErrorCode::kEndOfStream, "scripted CAN bus: script played");
      if (!changed_.wait_until(lock, deadline,
                               [this] { return !script_.empty() || finished_ || !running_; })) {
        return hal::make_error(hal::ErrorCode::kTimeout, "scripted CAN bus: no frame");
      }
      continue;
    }
    Step step = std::move(script_.front());
    script_.pop_front();
    if (auto* state = std::get_if<hal::BusState>(&step)) {
      state_ = *state;
      if (state_ == hal::BusState::kBusOff || state_ == hal::BusState::kDown) {
        ++statistics_.errors;
        return hal::make_error(hal::ErrorCode::kDisconnected,
                               std::string("scripted CAN bus: ") + hal::to_string(state_));
      }
      continue;
    }
    if (std::holds_alternative<Gap>(step)) {
      changed_.wait_until(lock, deadline, [this] { return !running_; });
      return hal::make_error(hal::ErrorCode::kTimeout, "scripted CAN bus: gap in the script");
    }
    --queued_frames_;
    if (state_ == hal::BusState::kBusOff || state_ == hal::BusState::kDown) {
      ++statistics_.drops;  // a controller in bus-off or an interface that is down receives nothing
      continue;
    }
    ++statistics_.frames;
    return std::get<hal::CanFrame>(step);
  }
}

hal::Status ScriptedCanBus::send(const hal::CanFrame& frame) {
  std::scoped_lock lock(mutex_);
  if (!running_) return hal::make_error(hal::ErrorCode::kStopped, "scripted CAN bus: not started");
  if (state_ == hal::BusState::kBusOff || state_ == hal::BusState::kDown) {
    return hal::make_error(hal::ErrorCode::kDisconnected,
                           std::string("scripted CAN bus: ") + hal::to_string(state_));
  }
  sent_.push_back(frame);
  return {};
}

hal::BusState ScriptedCanBus::state() const {
  std::scoped_lock lock(mutex_);
  return state_;
}

hal::CanStatistics ScriptedCanBus::statistics() const {
  std::scoped_lock lock(mutex_);
  return statistics_;
}

std::deque<hal::CanFrame> ScriptedCanBus::sent() const {
  std::scoped_lock lock(mutex_);
  return sent_;
}

}  // namespace ravon::mocks::can

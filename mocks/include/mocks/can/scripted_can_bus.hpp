#pragma once
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <span>
#include <variant>

#include "hal/can_bus.hpp"

namespace ravon::mocks::can {

// A CAN bus that plays a script, with faults on purpose: garbage frames, bursts beyond its queue,
// gaps of silence and bus-off. A producer (a test, a simulator thread) appends to the script while a
// consumer receives; both sides are thread-safe.
class ScriptedCanBus final : public hal::CanBus {
 public:
  // Frames beyond `queue_capacity` waiting at once are dropped and counted, as a full socket would.
  explicit ScriptedCanBus(std::size_t queue_capacity = 4096);

  void push_frame(const hal::CanFrame& frame);
  void push_burst(std::span<const hal::CanFrame> frames);
  // `count` frames of random identifiers, lengths and bytes, stamped `received`; the same seed gives
  // the same garbage.
  void push_garbage(std::size_t count, std::uint32_t seed, hal::HostTime received);
  // A receive() that reaches the gap waits its timeout and reports kTimeout, once.
  void push_gap();
  // The bus state from this point of the script on; kBusOff and kDown make receive() report
  // kDisconnected until a later state step.
  void push_state(hal::BusState state);
  // No more script: once it is played, receive() reports kEndOfStream.
  void finish();

  hal::Status start() override;
  void stop() override;
  hal::Result<hal::CanFrame> receive(std::chrono::milliseconds timeout) override;
  // Sent frames are kept for the test to inspect.
  hal::Status send(const hal::CanFrame& frame) override;
  hal::BusState state() const override;
  hal::CanStatistics statistics() const override;
  std::deque<hal::CanFrame> sent() const;

 private:
  struct Gap {};
  using Step = std::variant<hal::CanFrame, Gap, hal::BusState>;

  void append(Step step);

  const std::size_t queue_capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Step> script_;
  std::size_t queued_frames_ = 0;
  std::deque<hal::CanFrame> sent_;
  bool running_ = false;
  bool finished_ = false;
  hal::BusState state_ = hal::BusState::kErrorActive;
  hal::CanStatistics statistics_;
};

}  // namespace ravon::mocks::can

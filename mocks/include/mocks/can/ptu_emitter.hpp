#pragma once
#include <cstdint>

#include "drivers/can/ptu_protocol.hpp"
#include "hal/head.hpp"
#include "mocks/can/scripted_can_bus.hpp"

namespace ravon::mocks::can {

// Puts pan/tilt unit samples on a bus as the unit would: its two protocol frames per sample, stamped on
// arrival at the sample's host time plus the frames' transmission time at `bitrate`, the time stamp frame
// carrying the acknowledgement of the last command taken.
class PtuEmitter {
 public:
  explicit PtuEmitter(ScriptedCanBus& bus, std::uint32_t bitrate = 500'000);

  void emit(const hal::HeadJointSample& sample);
  void acknowledge(std::uint8_t command_counter, drivers::can::ptu::CommandResult result);

 private:
  ScriptedCanBus& bus_;
  std::int64_t frame_time_ns_;
  std::uint8_t command_counter_ = 0;
  drivers::can::ptu::CommandResult command_result_ = drivers::can::ptu::CommandResult::kNoCommandYet;
};

}  // namespace ravon::mocks::can

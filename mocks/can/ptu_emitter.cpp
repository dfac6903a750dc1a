#include "mocks/can/ptu_emitter.hpp"

#include <array>

#include "mocks/can/frame_timing.hpp"

namespace ravon::mocks::can {
PtuEmitter::PtuEmitter(ScriptedCanBus& bus, std::uint32_t bitrate)
    : bus_(bus), frame_time_ns_(classic_frame_time_ns(bitrate)) {}

void PtuEmitter::acknowledge(std::uint8_t command_counter, drivers::can::ptu::CommandResult result) {
  command_counter_ = command_counter;
  command_result_ = result;
}

void PtuEmitter::emit(const hal::HeadJointSample& sample) {
  namespace ptu = drivers::can::ptu;
  const auto counter = static_cast<std::uint8_t>(sample.sequence);
  std::array<hal::CanFrame, 2> frames{
      ptu::encode(ptu::JointAnglesFrame{ptu::radians_to_raw(sample.pan_rad),
                                        ptu::radians_to_raw(sample.tilt_rad), sample.status, counter}),
      ptu::encode(ptu::TimeStampFrame{drivers::can::wrapping_microseconds(sample.stamps.device),
                                      command_counter_, command_result_, counter})};
  stamp_on_arrival(frames, sample.stamps.host_arrival, frame_time_ns_);
  bus_.push_burst(frames);
}

}  // namespace ravon::mocks::can

#include "mocks/can/dsp_emitter.hpp"

#include "drivers/can/dsp_protocol.hpp"
#include "mocks/can/frame_timing.hpp"

namespace ravon::mocks::can {
DspEmitter::DspEmitter(ScriptedCanBus& bus, std::uint32_t bitrate)
    : bus_(bus), frame_time_ns_(classic_frame_time_ns(bitrate)) {}

void DspEmitter::emit(const hal::WheelSample& sample) {
  auto frames = drivers::can::dsp::encode_sample(sample);
  stamp_on_arrival(frames, sample.stamps.host_arrival, frame_time_ns_);
  bus_.push_burst(frames);
}

}  // namespace ravon::mocks::can

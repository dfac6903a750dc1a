#include "mocks/can/dsp_emitter.hpp"

#include "drivers/can/dsp_protocol.hpp"

namespace ravon::mocks::can {
namespace {

// A classic 8-byte data frame with an 11-bit id is about 111 bits on the wire, before stuffing.
constexpr std::int64_t kBitsPerFrame = 111;

}  // namespace

DspEmitter::DspEmitter(ScriptedCanBus& bus, std::uint32_t bitrate)
    : bus_(bus), frame_time_ns_(kBitsPerFrame * 1'000'000'000 / bitrate) {}

void DspEmitter::emit(const hal::WheelSample& sample) {
  auto frames = drivers::can::dsp::encode_sample(sample);
  std::int64_t offset = frame_time_ns_;
  for (auto& frame : frames) {
    frame.received.ns = sample.stamps.host_arrival.ns + offset;
    frame.stamp_source = hal::StampSource::kKernel;
    offset += frame_time_ns_;
  }
  bus_.push_burst(frames);
}

}  // namespace ravon::mocks::can

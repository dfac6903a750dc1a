// The encoder DSP codec and stream decoder: arbitrary frames are refused with a reason or decoded, a decoded
// frame encodes back to the same bytes, and the decoder's counts stay consistent.
#include <cstdint>

#include "can_frame_input.hpp"
#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/dsp_protocol.hpp"
#include "fuzz_input.hpp"

namespace {

using namespace ravon;
namespace dsp = drivers::can::dsp;

template <typename Decoded>
void check_round_trip(const tl::expected<Decoded, dsp::Rejection>& decoded, const hal::CanFrame& frame) {
  if (decoded)
    fuzz::require(fuzz::same_payload(dsp::encode(*decoded), frame), "decode then encode changes the frame");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  drivers::can::DspDecoder decoder;
  std::uint64_t delivered = 0;
  std::size_t at = 0;
  while (const auto next = fuzz::next_can_frame(data, size, at)) {
    const hal::CanFrame& frame = *next;
    check_round_trip(dsp::decode_wheel_ticks(frame), frame);
    check_round_trip(dsp::decode_steering(frame), frame);
    check_round_trip(dsp::decode_time_status(frame), frame);
    const auto result = decoder.push(frame);
    fuzz::require(!(result.sample && result.rejection), "a frame both delivered a sample and was refused");
    if (result.sample) ++delivered;
  }
  fuzz::require(decoder.statistics().samples == delivered, "sample count differs from samples delivered");
  return 0;
}

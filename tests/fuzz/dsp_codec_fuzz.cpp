// The encoder DSP codec and stream decoder: arbitrary frames are refused with a reason or decoded, a decoded
// frame encodes back to the same bytes, and the decoder's counts stay consistent.
#include <cstdint>
#include <cstring>

#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/dsp_protocol.hpp"
#include "fuzz_input.hpp"

namespace {

using namespace ravon;
namespace dsp = drivers::can::dsp;

bool same_payload(const hal::CanFrame& a, const hal::CanFrame& b) {
  return a.id == b.id && a.length == b.length && std::memcmp(a.data.data(), b.data.data(), a.length) == 0;
}

template <typename Decoded>
void check_round_trip(const tl::expected<Decoded, dsp::Rejection>& decoded, const hal::CanFrame& frame) {
  if (decoded)
    fuzz::require(same_payload(dsp::encode(*decoded), frame), "decode then encode changes the frame");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  drivers::can::DspDecoder decoder;
  std::uint64_t delivered = 0;
  // Each frame: 2 bytes of identifier, 1 byte of length, then up to 8 bytes of payload.
  for (std::size_t at = 0; at + 3 <= size;) {
    hal::CanFrame frame;
    frame.id = static_cast<std::uint32_t>(data[at] | (data[at + 1] << 8)) & 0x7FF;
    frame.length = data[at + 2] % 10;  // 9 is a wrong DLC on purpose
    at += 3;
    const std::size_t bytes =
        std::min<std::size_t>({frame.length, hal::CanFrame::kMaxClassicData, size - at});
    std::memcpy(frame.data.data(), data + at, bytes);
    at += bytes;
    frame.received.ns = static_cast<std::int64_t>(at) * 1000;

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

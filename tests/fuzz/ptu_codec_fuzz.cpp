// The pan/tilt unit codec and stream decoder: arbitrary frames are refused with a reason or decoded, a
// decoded frame encodes back to the same bytes, and the decoder's counts and samples stay consistent.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>

#include "can_frame_input.hpp"
#include "drivers/can/ptu_decoder.hpp"
#include "drivers/can/ptu_protocol.hpp"
#include "fuzz_input.hpp"

namespace {

using namespace ravon;
namespace ptu = drivers::can::ptu;

template <typename Decoded>
void check_round_trip(const tl::expected<Decoded, ptu::Rejection>& decoded, const hal::CanFrame& frame) {
  if (decoded)
    fuzz::require(fuzz::same_payload(ptu::encode(*decoded), frame), "decode then encode changes the frame");
}

bool is_sample_frame(const hal::CanFrame& frame) {
  return frame.id == ptu::kJointAnglesId || frame.id == ptu::kTimeStampId;
}

void check_sample(const hal::HeadJointSample& sample) {
  constexpr double kMaxRadians = -ptu::kMinDegrees * std::numbers::pi / 180.0 + 1e-9;
  fuzz::require(std::isfinite(sample.pan_rad) && std::abs(sample.pan_rad) <= kMaxRadians, "pan out of range");
  fuzz::require(std::isfinite(sample.tilt_rad) && std::abs(sample.tilt_rad) <= kMaxRadians,
                "tilt out of range");
  fuzz::require(sample.stamps.device.counter_bits == ptu::kTimeBits,
                "device time is not the raw 32-bit stamp");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  drivers::can::PtuDecoder decoder;
  std::uint64_t pushed = 0;
  std::uint64_t delivered = 0;
  std::uint64_t refused = 0;
  std::optional<std::uint32_t> last_sequence;
  std::size_t at = 0;
  while (const auto next = fuzz::next_can_frame(data, size, at)) {
    const hal::CanFrame& frame = *next;
    check_round_trip(ptu::decode_joint_angles(frame), frame);
    check_round_trip(ptu::decode_time_stamp(frame), frame);
    check_round_trip(ptu::decode_command(frame), frame);
    const auto result = decoder.push(frame);
    ++pushed;
    fuzz::require(!(result.sample && result.rejection), "a frame both delivered a sample and was refused");
    fuzz::require(is_sample_frame(frame) || (!result.sample && !result.rejection),
                  "a foreign frame delivered a sample or was refused");
    if (result.rejection) ++refused;
    if (result.sample) {
      ++delivered;
      check_sample(*result.sample);
      fuzz::require(!last_sequence || result.sample->sequence > *last_sequence,
                    "the sequence did not advance");
      last_sequence = result.sample->sequence;
    }
  }
  const auto& statistics = decoder.statistics();
  fuzz::require(statistics.samples == delivered, "sample count differs from samples delivered");
  fuzz::require(statistics.rejected_total() == refused, "rejection count differs from refusals returned");
  fuzz::require(statistics.frames + statistics.foreign_frames == pushed, "frames went uncounted");
  return 0;
}

#pragma once
#include <cstdint>
#include <span>

#include "hal/can.hpp"

namespace ravon::mocks::can {

// A classic 8-byte data frame with an 11-bit id is about 111 bits on the wire, before stuffing.
constexpr std::int64_t kBitsPerClassicFrame = 111;

constexpr std::int64_t classic_frame_time_ns(std::uint32_t bitrate) {
  return kBitsPerClassicFrame * 1'000'000'000 / bitrate;
}

// One device's frames of one sample, sent back to back: each stamped on arrival (by the kernel) at the
// sample's host time plus the wire time of the frames up to it.
inline void stamp_on_arrival(std::span<hal::CanFrame> frames, hal::HostTime sample_arrival,
                             std::int64_t frame_time_ns) {
  std::int64_t offset = frame_time_ns;
  for (hal::CanFrame& frame : frames) {
    frame.received.ns = sample_arrival.ns + offset;
    frame.stamp_source = hal::StampSource::kKernel;
    offset += frame_time_ns;
  }
}

}  // namespace ravon::mocks::can

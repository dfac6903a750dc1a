#pragma once
// Reads a fuzz input as a stream of classic CAN frames, for the CAN protocols' targets: 2 bytes of
// identifier (11 bits kept), 1 byte of length (modulo 10, so that 9 is a wrong DLC on purpose), then up to
// 8 bytes of payload.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>

#include "hal/can.hpp"

namespace ravon::fuzz {

// The frame at `at`, which moves past it; nullopt at the end of the input. The receive stamp grows with
// the offset.
inline std::optional<hal::CanFrame> next_can_frame(const std::uint8_t* data, std::size_t size,
                                                   std::size_t& at) {
  if (at + 3 > size) return std::nullopt;
  hal::CanFrame frame;
  frame.id = static_cast<std::uint32_t>(data[at] | (data[at + 1] << 8)) & 0x7FF;
  frame.length = data[at + 2] % 10;
  at += 3;
  const std::size_t bytes = std::min<std::size_t>({frame.length, hal::CanFrame::kMaxClassicData, size - at});
  std::memcpy(frame.data.data(), data + at, bytes);
  at += bytes;
  frame.received.ns = static_cast<std::int64_t>(at) * 1000;
  return frame;
}

inline bool same_payload(const hal::CanFrame& a, const hal::CanFrame& b) {
  return a.id == b.id && a.length == b.length && std::memcmp(a.data.data(), b.data.data(), a.length) == 0;
}

}  // namespace ravon::fuzz

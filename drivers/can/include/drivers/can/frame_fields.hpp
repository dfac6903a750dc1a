#pragma once
// The frame primitives every RAVON CAN protocol shares (the encoder DSP's, the pan/tilt unit's): Intel
// bit fields, the sealed frame of 8 bytes that a counter (byte 6) and a CRC-8 (byte 7) close, and the
// 32-bit microsecond time stamp.
#include <cstdint>
#include <tl/expected.hpp>

#include "hal/can.hpp"
#include "hal/time.hpp"

namespace ravon::drivers::can {

// CRC-8 SAE J1850 (polynomial 0x1D, initial 0xFF, final XOR 0xFF) over the 11-bit identifier
// (low byte, then high byte) and the first seven payload bytes.
std::uint8_t checksum(std::uint32_t id, const std::uint8_t* payload7);

// Bit-field access in Intel (little-endian) order, as a DBC `@1` signal describes it.
std::uint64_t read_bits(const std::uint8_t* data, int start_bit, int length);
void write_bits(std::uint8_t* data, int start_bit, int length, std::uint64_t value);

inline constexpr std::uint8_t kSealedFrameLength = 8;
inline constexpr int kCounterStartBit = 48;
inline constexpr int kChecksumStartBit = 56;

// A classic frame of kSealedFrameLength zero bytes on `id`.
hal::CanFrame blank_frame(std::uint32_t id);
// Writes the counter and then the checksum over the identifier and bytes 0-6.
void seal(hal::CanFrame& frame, std::uint8_t counter);

// The frame's counter, or why it is not a sealed frame on `expected_id`, in the protocol's own
// Rejection (which has kWrongIdentifier, kWrongFormat, kWrongLength and kBadChecksum).
template <typename Rejection>
tl::expected<std::uint8_t, Rejection> check_sealed(const hal::CanFrame& frame, std::uint32_t expected_id) {
  if (frame.id != expected_id) return tl::unexpected(Rejection::kWrongIdentifier);
  if (frame.extended || frame.remote || frame.fd) return tl::unexpected(Rejection::kWrongFormat);
  if (frame.length != kSealedFrameLength) return tl::unexpected(Rejection::kWrongLength);
  if (checksum(frame.id, frame.data.data()) != read_bits(frame.data.data(), kChecksumStartBit, 8))
    return tl::unexpected(Rejection::kBadChecksum);
  return static_cast<std::uint8_t>(read_bits(frame.data.data(), kCounterStartBit, 8));
}

// A device time taken to microseconds and wrapped to 32 bits, as the devices' time stamps carry it.
std::uint32_t wrapping_microseconds(const hal::DeviceTime& time);

}  // namespace ravon::drivers::can

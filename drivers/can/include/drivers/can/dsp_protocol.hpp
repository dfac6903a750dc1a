#pragma once
// The encoder DSP's CAN protocol. drivers/can/src/ravon_dsp.dbc is its written form; a test checks
// that this codec and the DBC agree bit for bit.
//
// One DSP sample is three classic frames of 8 bytes, sent in this order with the same counter:
//   0x180 DSP_WheelTicks   four 12-bit wrapping encoder tick counters (FL, FR, RL, RR)
//   0x181 DSP_Steering     four 12-bit signed steering angles, 1 mrad per bit, left positive
//   0x182 DSP_TimeStatus   32-bit wrapping microsecond time stamp, 16 status flags
// Every frame ends with the sample counter (byte 6) and a CRC-8 (byte 7) over the identifier and
// bytes 0-6. All signals are little-endian (Intel) bit fields (drivers/can/frame_fields.hpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <tl/expected.hpp>

#include "drivers/can/frame_fields.hpp"
#include "hal/can.hpp"
#include "hal/wheels.hpp"

namespace ravon::drivers::can::dsp {

inline constexpr std::uint32_t kWheelTicksId = 0x180;
inline constexpr std::uint32_t kSteeringId = 0x181;
inline constexpr std::uint32_t kTimeStatusId = 0x182;
inline constexpr std::uint8_t kFrameLength = kSealedFrameLength;

inline constexpr int kTickBits = 12;
inline constexpr std::uint32_t kTickModulus = 1U << kTickBits;
inline constexpr int kSteeringBits = 12;
inline constexpr double kSteeringRadPerBit = 0.001;
inline constexpr int kTimeBits = 32;
inline constexpr std::uint64_t kTimeTicksPerSecond = 1'000'000;

// Status flags (DSP_TimeStatus.Status).
inline constexpr std::uint16_t kEncoderFaultFL = 1U << 0;
inline constexpr std::uint16_t kEncoderFaultFR = 1U << 1;
inline constexpr std::uint16_t kEncoderFaultRL = 1U << 2;
inline constexpr std::uint16_t kEncoderFaultRR = 1U << 3;
inline constexpr std::uint16_t kSteeringFault = 1U << 4;
inline constexpr std::uint16_t kRestarted = 1U << 5;  // first sample after a DSP reset: counters restart

// Why a frame, or the sample it belongs to, was refused. Every refusal is counted by its reason.
enum class Rejection {
  kWrongFormat,         // extended, remote or FD frame on a DSP identifier
  kWrongLength,         // DLC other than 8
  kBadChecksum,         // CRC-8 mismatch
  kIncompleteSample,    // a sample's frames did not all arrive with the same counter, in order
  kDuplicateSample,     // the same counter as the last accepted sample
  kImpossibleTickJump,  // a wheel moved more ticks than the vehicle can between two samples
  kTimeNotAdvancing,    // the DSP time stamp stood still or went backwards
  kWrongIdentifier,     // a frame handed to the decoder of another DSP message
};
inline constexpr std::size_t kRejectionCount = 8;

const char* to_string(Rejection rejection);

struct WheelTicksFrame {
  std::array<std::uint16_t, 4> ticks{};  // raw 12-bit counters, FL, FR, RL, RR
  std::uint8_t counter = 0;
};

struct SteeringFrame {
  std::array<std::int16_t, 4> steering{};  // raw signed 12-bit values, 1 mrad per bit
  std::uint8_t counter = 0;
};

struct TimeStatusFrame {
  std::uint32_t time_us = 0;
  std::uint16_t status = 0;
  std::uint8_t counter = 0;
};

hal::CanFrame encode(const WheelTicksFrame& frame);
hal::CanFrame encode(const SteeringFrame& frame);
hal::CanFrame encode(const TimeStatusFrame& frame);

// Each decoder expects a frame with its identifier and checks format, length and checksum.
tl::expected<WheelTicksFrame, Rejection> decode_wheel_ticks(const hal::CanFrame& frame);
tl::expected<SteeringFrame, Rejection> decode_steering(const hal::CanFrame& frame);
tl::expected<TimeStatusFrame, Rejection> decode_time_status(const hal::CanFrame& frame);

// The three frames of one sample, in sending order: ticks wrap to 12 bits, the time stamp is taken
// to microseconds and wraps to 32 bits, the counter is the sequence modulo 256.
std::array<hal::CanFrame, 3> encode_sample(const hal::WheelSample& sample);

// Steering angle <-> raw 12-bit value; out-of-range angles saturate.
std::int16_t steering_to_raw(double radians);
double steering_from_raw(std::int16_t raw);

}  // namespace ravon::drivers::can::dsp

#pragma once
// The pan/tilt unit's CAN protocol. drivers/can/src/ravon_ptu.dbc is its written form; a test checks
// that this codec and the DBC agree bit for bit.
//
// The unit carries the stereo head and sends one sample of its two joints at 100 Hz, two classic frames
// of 8 bytes with the same counter, in this order:
//   0x190 PTU_JointAngles  signed pan and tilt angles, 0.01 degree per bit, 16 status flags
//   0x191 PTU_TimeStamp    32-bit wrapping microsecond time stamp of the unit's own clock and the
//                          acknowledgement of the last command; it closes the sample
// and takes commands from the host:
//   0x198 PTU_Command      position, velocity or stop, with pan and tilt targets
// Every frame ends with a counter (byte 6) and the CRC-8 of drivers/can/frame_fields.hpp (byte 7).
// All signals are little-endian (Intel) bit fields.
#include <array>
#include <cstddef>
#include <cstdint>
#include <tl/expected.hpp>

#include "drivers/can/frame_fields.hpp"
#include "hal/can.hpp"
#include "hal/head.hpp"

namespace ravon::drivers::can::ptu {

inline constexpr std::uint32_t kJointAnglesId = 0x190;
inline constexpr std::uint32_t kTimeStampId = 0x191;
inline constexpr std::uint32_t kCommandId = 0x198;
inline constexpr std::uint8_t kFrameLength = kSealedFrameLength;

// Joint angles (degrees) and command targets (degrees or degrees per second) share one scale.
inline constexpr double kDegreesPerBit = 0.01;
inline constexpr double kMinDegrees = -327.68;
inline constexpr double kMaxDegrees = 327.67;
inline constexpr int kTimeBits = 32;
inline constexpr std::uint64_t kTimeTicksPerSecond = 1'000'000;

// Status flags (PTU_JointAngles.Status).
inline constexpr std::uint16_t kPanFault = 1U << 0;
inline constexpr std::uint16_t kTiltFault = 1U << 1;
inline constexpr std::uint16_t kMoving = 1U << 2;
inline constexpr std::uint16_t kAtLimit = 1U << 3;
inline constexpr std::uint16_t kRestarted = 1U << 4;  // first sample after a restart: counters restart

// Why a frame, or the sample it belongs to, was refused. Every refusal is counted by its reason.
enum class Rejection {
  kWrongFormat,       // extended, remote or FD frame on a PTU identifier
  kWrongLength,       // DLC other than 8
  kBadChecksum,       // CRC-8 mismatch
  kIncompleteSample,  // a sample's two frames did not both arrive with the same counter, in order
  kDuplicateSample,   // the same counter as the last accepted sample
  kImpossibleJump,    // a joint moved faster than the unit can between two samples
  kTimeNotAdvancing,  // the unit's time stamp stood still or went backwards
  kWrongIdentifier,   // a frame handed to the decoder of another PTU message
  kReservedNotZero,   // a command whose reserved byte is set
  kUnknownMode,       // a command whose mode is none of CommandMode
};
inline constexpr std::size_t kRejectionCount = 10;

const char* to_string(Rejection rejection);

// PTU_TimeStamp.CommandResult: what the unit made of the last command it took. Other values are
// passed on as they came.
enum class CommandResult : std::uint8_t {
  kAccepted = 0,
  kBeyondJointLimits = 1,
  kUnknownMode = 2,
  kRateTooHigh = 3,
  kNoCommandYet = 255,
};

enum class CommandMode : std::uint8_t {
  kPosition = 0,  // targets are angles, degrees
  kVelocity = 1,  // targets are rates, degrees per second
  kStop = 2,      // targets are ignored
};

struct JointAnglesFrame {
  std::int16_t pan = 0;  // raw, kDegreesPerBit
  std::int16_t tilt = 0;
  std::uint16_t status = 0;
  std::uint8_t counter = 0;
};

struct TimeStampFrame {
  std::uint32_t time_us = 0;
  std::uint8_t command_counter = 0;  // the counter of the last command the unit took
  CommandResult command_result = CommandResult::kNoCommandYet;
  std::uint8_t counter = 0;  // the same as its PTU_JointAngles frame's
};

struct CommandFrame {
  CommandMode mode = CommandMode::kStop;
  std::int16_t pan = 0;  // raw, kDegreesPerBit (per second in velocity mode)
  std::int16_t tilt = 0;
  std::uint8_t counter = 0;
};

hal::CanFrame encode(const JointAnglesFrame& frame);
hal::CanFrame encode(const TimeStampFrame& frame);
hal::CanFrame encode(const CommandFrame& frame);  // the reserved byte is written as 0

// Each decoder expects a frame with its identifier and checks format, length and checksum;
// decode_command also checks the mode and the reserved byte.
tl::expected<JointAnglesFrame, Rejection> decode_joint_angles(const hal::CanFrame& frame);
tl::expected<TimeStampFrame, Rejection> decode_time_stamp(const hal::CanFrame& frame);
tl::expected<CommandFrame, Rejection> decode_command(const hal::CanFrame& frame);

// The two frames of one sample, in sending order: angles are quantised to kDegreesPerBit and saturate,
// the time stamp is taken to microseconds and wraps to 32 bits, the counter is the sequence modulo 256.
// A sample carries no command acknowledgement, so the time stamp says kNoCommandYet.
std::array<hal::CanFrame, 2> encode_sample(const hal::HeadJointSample& sample);

// Angle (or rate) <-> raw 16-bit value; out-of-range values saturate, NaN becomes 0.
std::int16_t degrees_to_raw(double degrees);
double degrees_from_raw(std::int16_t raw);
std::int16_t radians_to_raw(double radians);
double radians_from_raw(std::int16_t raw);

}  // namespace ravon::drivers::can::ptu

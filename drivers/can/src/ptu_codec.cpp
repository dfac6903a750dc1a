#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "drivers/can/frame_fields.hpp"
#include "drivers/can/ptu_protocol.hpp"

namespace ravon::drivers::can::ptu {
namespace {

constexpr int kPanStartBit = 0;
constexpr int kTiltStartBit = 16;
constexpr int kAngleBits = 16;
constexpr int kStatusStartBit = 32;
constexpr int kStatusBits = 16;
constexpr int kTimeStartBit = 0;
constexpr int kCommandCounterStartBit = 32;
constexpr int kCommandResultStartBit = 40;
constexpr int kModeStartBit = 0;
constexpr int kPanTargetStartBit = 8;
constexpr int kTiltTargetStartBit = 24;
constexpr int kReservedStartBit = 40;
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

void write_angle(hal::CanFrame& frame, int start_bit, std::int16_t raw) {
  write_bits(frame.data.data(), start_bit, kAngleBits, static_cast<std::uint16_t>(raw));
}

std::int16_t read_angle(const hal::CanFrame& frame, int start_bit) {
  return static_cast<std::int16_t>(read_bits(frame.data.data(), start_bit, kAngleBits));
}

std::uint8_t read_byte(const hal::CanFrame& frame, int start_bit) {
  return static_cast<std::uint8_t>(read_bits(frame.data.data(), start_bit, 8));
}

bool is_known(CommandMode mode) {
  return mode == CommandMode::kPosition || mode == CommandMode::kVelocity || mode == CommandMode::kStop;
}

}  // namespace

const char* to_string(Rejection rejection) {
  switch (rejection) {
    case Rejection::kWrongFormat:
      return "wrong format";
    case Rejection::kWrongLength:
      return "wrong length";
    case Rejection::kBadChecksum:
      return "bad checksum";
    case Rejection::kIncompleteSample:
      return "incomplete sample";
    case Rejection::kDuplicateSample:
      return "duplicate sample";
    case Rejection::kImpossibleJump:
      return "impossible jump";
    case Rejection::kTimeNotAdvancing:
      return "time not advancing";
    case Rejection::kWrongIdentifier:
      return "wrong identifier";
    case Rejection::kReservedNotZero:
      return "reserved not zero";
    case Rejection::kUnknownMode:
      return "unknown mode";
  }
  return "unknown";
}

std::int16_t degrees_to_raw(double degrees) {
  if (std::isnan(degrees)) return 0;
  const double steps = std::round(degrees / kDegreesPerBit);
  return static_cast<std::int16_t>(std::clamp(steps, double{std::numeric_limits<std::int16_t>::min()},
                                              double{std::numeric_limits<std::int16_t>::max()}));
}

double degrees_from_raw(std::int16_t raw) {
  return raw * kDegreesPerBit;
}

std::int16_t radians_to_raw(double radians) {
  return degrees_to_raw(radians * kDegreesPerRadian);
}

double radians_from_raw(std::int16_t raw) {
  return degrees_from_raw(raw) / kDegreesPerRadian;
}

hal::CanFrame encode(const JointAnglesFrame& angles) {
  auto frame = blank_frame(kJointAnglesId);
  write_angle(frame, kPanStartBit, angles.pan);
  write_angle(frame, kTiltStartBit, angles.tilt);
  write_bits(frame.data.data(), kStatusStartBit, kStatusBits, angles.status);
  seal(frame, angles.counter);
  return frame;
}

hal::CanFrame encode(const TimeStampFrame& time_stamp) {
  auto frame = blank_frame(kTimeStampId);
  write_bits(frame.data.data(), kTimeStartBit, kTimeBits, time_stamp.time_us);
  write_bits(frame.data.data(), kCommandCounterStartBit, 8, time_stamp.command_counter);
  write_bits(frame.data.data(), kCommandResultStartBit, 8,
             static_cast<std::uint8_t>(time_stamp.command_result));
  seal(frame, time_stamp.counter);
  return frame;
}

hal::CanFrame encode(const CommandFrame& command) {
  auto frame = blank_frame(kCommandId);
  write_bits(frame.data.data(), kModeStartBit, 8, static_cast<std::uint8_t>(command.mode));
  write_angle(frame, kPanTargetStartBit, command.pan);
  write_angle(frame, kTiltTargetStartBit, command.tilt);
  seal(frame, command.counter);
  return frame;
}

std::array<hal::CanFrame, 2> encode_sample(const hal::HeadJointSample& sample) {
  const auto counter = static_cast<std::uint8_t>(sample.sequence & 0xFF);
  const JointAnglesFrame angles{.pan = radians_to_raw(sample.pan_rad),
                                .tilt = radians_to_raw(sample.tilt_rad),
                                .status = sample.status,
                                .counter = counter};
  const TimeStampFrame time_stamp{.time_us = wrapping_microseconds(sample.stamps.device), .counter = counter};
  return {encode(angles), encode(time_stamp)};
}

tl::expected<JointAnglesFrame, Rejection> decode_joint_angles(const hal::CanFrame& frame) {
  return check_sealed<Rejection>(frame, kJointAnglesId).map([&frame](std::uint8_t counter) {
    return JointAnglesFrame{
        .pan = read_angle(frame, kPanStartBit),
        .tilt = read_angle(frame, kTiltStartBit),
        .status = static_cast<std::uint16_t>(read_bits(frame.data.data(), kStatusStartBit, kStatusBits)),
        .counter = counter};
  });
}

tl::expected<TimeStampFrame, Rejection> decode_time_stamp(const hal::CanFrame& frame) {
  return check_sealed<Rejection>(frame, kTimeStampId).map([&frame](std::uint8_t counter) {
    return TimeStampFrame{
        .time_us = static_cast<std::uint32_t>(read_bits(frame.data.data(), kTimeStartBit, kTimeBits)),
        .command_counter = read_byte(frame, kCommandCounterStartBit),
        .command_result = static_cast<CommandResult>(read_byte(frame, kCommandResultStartBit)),
        .counter = counter};
  });
}

tl::expected<CommandFrame, Rejection> decode_command(const hal::CanFrame& frame) {
  return check_sealed<Rejection>(frame, kCommandId)
      .and_then([&frame](std::uint8_t counter) -> tl::expected<CommandFrame, Rejection> {
        const auto mode = static_cast<CommandMode>(read_byte(frame, kModeStartBit));
        if (!is_known(mode)) return tl::unexpected(Rejection::kUnknownMode);
        if (read_byte(frame, kReservedStartBit) != 0) return tl::unexpected(Rejection::kReservedNotZero);
        return CommandFrame{.mode = mode,
                            .pan = read_angle(frame, kPanTargetStartBit),
                            .tilt = read_angle(frame, kTiltTargetStartBit),
                            .counter = counter};
      });
}

}  // namespace ravon::drivers::can::ptu

#include <algorithm>
#include <cmath>

#include "drivers/can/dsp_protocol.hpp"
#include "drivers/can/frame_fields.hpp"

namespace ravon::drivers::can::dsp {
namespace {

constexpr int kTickStartBits[4] = {0, 12, 24, 36};
constexpr int kTimeStartBit = 0;
constexpr int kStatusStartBit = 32;
constexpr int kStatusBits = 16;

std::int16_t sign_extend_12(std::uint64_t raw) {
  const auto value = static_cast<std::int32_t>(raw & 0xFFF);
  return static_cast<std::int16_t>(value >= 0x800 ? value - 0x1000 : value);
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
    case Rejection::kImpossibleTickJump:
      return "impossible tick jump";
    case Rejection::kTimeNotAdvancing:
      return "time not advancing";
    case Rejection::kWrongIdentifier:
      return "wrong identifier";
  }
  return "unknown";
}

std::int16_t steering_to_raw(double radians) {
  const double steps = std::round(radians / kSteeringRadPerBit);
  return static_cast<std::int16_t>(std::clamp(steps, -2048.0, 2047.0));
}

double steering_from_raw(std::int16_t raw) {
  return raw * kSteeringRadPerBit;
}

hal::CanFrame encode(const WheelTicksFrame& ticks) {
  auto frame = blank_frame(kWheelTicksId);
  for (std::size_t wheel = 0; wheel < 4; ++wheel) {
    write_bits(frame.data.data(), kTickStartBits[wheel], kTickBits, ticks.ticks[wheel] % kTickModulus);
  }
  seal(frame, ticks.counter);
  return frame;
}

hal::CanFrame encode(const SteeringFrame& steering) {
  auto frame = blank_frame(kSteeringId);
  for (std::size_t wheel = 0; wheel < 4; ++wheel) {
    const auto raw = static_cast<std::uint16_t>(steering.steering[wheel]) & 0xFFFU;
    write_bits(frame.data.data(), kTickStartBits[wheel], kSteeringBits, raw);
  }
  seal(frame, steering.counter);
  return frame;
}

hal::CanFrame encode(const TimeStatusFrame& time_status) {
  auto frame = blank_frame(kTimeStatusId);
  write_bits(frame.data.data(), kTimeStartBit, kTimeBits, time_status.time_us);
  write_bits(frame.data.data(), kStatusStartBit, kStatusBits, time_status.status);
  seal(frame, time_status.counter);
  return frame;
}

std::array<hal::CanFrame, 3> encode_sample(const hal::WheelSample& sample) {
  const auto counter = static_cast<std::uint8_t>(sample.sequence & 0xFF);
  WheelTicksFrame ticks{.counter = counter};
  SteeringFrame steering{.counter = counter};
  for (std::size_t wheel = 0; wheel < 4; ++wheel) {
    const auto wrapped = sample.ticks[wheel] % static_cast<std::int64_t>(kTickModulus);
    ticks.ticks[wheel] = static_cast<std::uint16_t>(wrapped < 0 ? wrapped + kTickModulus : wrapped);
    steering.steering[wheel] = steering_to_raw(sample.steering_rad[wheel]);
  }
  const TimeStatusFrame time_status{
      .time_us = wrapping_microseconds(sample.stamps.device), .status = sample.status, .counter = counter};
  return {encode(ticks), encode(steering), encode(time_status)};
}

tl::expected<WheelTicksFrame, Rejection> decode_wheel_ticks(const hal::CanFrame& frame) {
  return check_sealed<Rejection>(frame, kWheelTicksId).map([&frame](std::uint8_t counter) {
    WheelTicksFrame ticks;
    for (std::size_t wheel = 0; wheel < 4; ++wheel) {
      ticks.ticks[wheel] =
          static_cast<std::uint16_t>(read_bits(frame.data.data(), kTickStartBits[wheel], kTickBits));
    }
    ticks.counter = counter;
    return ticks;
  });
}

tl::expected<SteeringFrame, Rejection> decode_steering(const hal::CanFrame& frame) {
  return check_sealed<Rejection>(frame, kSteeringId).map([&frame](std::uint8_t counter) {
    SteeringFrame steering;
    for (std::size_t wheel = 0; wheel < 4; ++wheel) {
      steering.steering[wheel] =
          sign_extend_12(read_bits(frame.data.data(), kTickStartBits[wheel], kSteeringBits));
    }
    steering.counter = counter;
    return steering;
  });
}

tl::expected<TimeStatusFrame, Rejection> decode_time_status(const hal::CanFrame& frame) {
  return check_sealed<Rejection>(frame, kTimeStatusId).map([&frame](std::uint8_t counter) {
    TimeStatusFrame time_status;
    time_status.time_us = static_cast<std::uint32_t>(read_bits(frame.data.data(), kTimeStartBit, kTimeBits));
    time_status.status =
        static_cast<std::uint16_t>(read_bits(frame.data.data(), kStatusStartBit, kStatusBits));
    time_status.counter = counter;
    return time_status;
  });
}

}  // namespace ravon::drivers::can::dsp

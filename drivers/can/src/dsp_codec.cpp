#include <algorithm>
#include <cmath>

#include "drivers/can/dsp_protocol.hpp"

namespace ravon::drivers::can::dsp {
namespace {

constexpr int kCounterStartBit = 48;
constexpr int kChecksumStartBit = 56;
constexpr int kTickStartBits[4] = {0, 12, 24, 36};
constexpr int kTimeStartBit = 0;
constexpr int kStatusStartBit = 32;
constexpr int kStatusBits = 16;

hal::CanFrame blank_frame(std::uint32_t id) {
  hal::CanFrame frame;
  frame.id = id;
  frame.length = kFrameLength;
  return frame;
}

void seal(hal::CanFrame& frame, std::uint8_t counter) {
  write_bits(frame.data.data(), kCounterStartBit, 8, counter);
  write_bits(frame.data.data(), kChecksumStartBit, 8, checksum(frame.id, frame.data.data()));
}

tl::expected<std::uint8_t, Rejection> check(const hal::CanFrame& frame, std::uint32_t expected_id) {
  if (frame.id != expected_id) return tl::unexpected(Rejection::kWrongIdentifier);
  if (frame.extended || frame.remote || frame.fd) return tl::unexpected(Rejection::kWrongFormat);
  if (frame.length != kFrameLength) return tl::unexpected(Rejection::kWrongLength);
  if (checksum(frame.id, frame.data.data()) != read_bits(frame.data.data(), kChecksumStartBit, 8))
    return tl::unexpected(Rejection::kBadChecksum);
  return static_cast<std::uint8_t>(read_bits(frame.data.data(), kCounterStartBit, 8));
}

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

std::uint64_t read_bits(const std::uint8_t* data, int start_bit, int length) {
  std::uint64_t value = 0;
  for (int i = 0; i < length; ++i) {
    const int bit = start_bit + i;
    const auto set = (data[bit / 8] >> (bit % 8)) & 1U;
    value |= static_cast<std::uint64_t>(set) << i;
  }
  return value;
}

void write_bits(std::uint8_t* data, int start_bit, int length, std::uint64_t value) {
  for (int i = 0; i < length; ++i) {
    const int bit = start_bit + i;
    const auto mask = static_cast<std::uint8_t>(1U << (bit % 8));
    if ((value >> i) & 1U) {
      data[bit / 8] = static_cast<std::uint8_t>(data[bit / 8] | mask);
    } else {
      data[bit / 8] = static_cast<std::uint8_t>(data[bit / 8] & ~mask);
    }
  }
}

std::uint8_t checksum(std::uint32_t id, const std::uint8_t* payload7) {
  std::uint8_t crc = 0xFF;
  const auto feed = [&crc](std::uint8_t byte) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) {
      crc = static_cast<std::uint8_t>((crc & 0x80U) ? (crc << 1) ^ 0x1DU : crc << 1);
    }
  };
  feed(static_cast<std::uint8_t>(id & 0xFF));
  feed(static_cast<std::uint8_t>((id >> 8) & 0x07));
  for (int i = 0; i < 7; ++i) feed(payload7[i]);
  return static_cast<std::uint8_t>(crc ^ 0xFF);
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
  const auto& device = sample.stamps.device;
  const auto whole_seconds = device.ticks / device.ticks_per_second;
  const auto remainder = device.ticks % device.ticks_per_second;
  const auto micros =
      whole_seconds * kTimeTicksPerSecond + remainder * kTimeTicksPerSecond / device.ticks_per_second;
  const TimeStatusFrame time_status{.time_us = static_cast<std::uint32_t>(micros & 0xFFFFFFFFU),
                                    .status = sample.status,
                                    .counter = counter};
  return {encode(ticks), encode(steering), encode(time_status)};
}

tl::expected<WheelTicksFrame, Rejection> decode_wheel_ticks(const hal::CanFrame& frame) {
  return check(frame, kWheelTicksId).map([&frame](std::uint8_t counter) {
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
  return check(frame, kSteeringId).map([&frame](std::uint8_t counter) {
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
  return check(frame, kTimeStatusId).map([&frame](std::uint8_t counter) {
    TimeStatusFrame time_status;
    time_status.time_us = static_cast<std::uint32_t>(read_bits(frame.data.data(), kTimeStartBit, kTimeBits));
    time_status.status =
        static_cast<std::uint16_t>(read_bits(frame.data.data(), kStatusStartBit, kStatusBits));
    time_status.counter = counter;
    return time_status;
  });
}

}  // namespace ravon::drivers::can::dsp

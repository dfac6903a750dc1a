#include "drivers/can/frame_fields.hpp"

namespace ravon::drivers::can {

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

hal::CanFrame blank_frame(std::uint32_t id) {
  hal::CanFrame frame;
  frame.id = id;
  frame.length = kSealedFrameLength;
  return frame;
}

void seal(hal::CanFrame& frame, std::uint8_t counter) {
  write_bits(frame.data.data(), kCounterStartBit, 8, counter);
  write_bits(frame.data.data(), kChecksumStartBit, 8, checksum(frame.id, frame.data.data()));
}

std::uint32_t wrapping_microseconds(const hal::DeviceTime& time) {
  constexpr std::uint64_t kMicrosPerSecond = 1'000'000;
  const auto whole_seconds = time.ticks / time.ticks_per_second;
  const auto remainder = time.ticks % time.ticks_per_second;
  const auto micros = whole_seconds * kMicrosPerSecond + remainder * kMicrosPerSecond / time.ticks_per_second;
  return static_cast<std::uint32_t>(micros & 0xFFFFFFFFU);
}

}  // namespace ravon::drivers::can

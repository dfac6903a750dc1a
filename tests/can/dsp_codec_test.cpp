#include <gtest/gtest.h>

#include "drivers/can/dsp_protocol.hpp"
#include "drivers/can/frame_fields.hpp"

namespace dsp = ravon::drivers::can::dsp;
using ravon::hal::CanFrame;

TEST(DspCodec, WheelTicksRoundTripEveryField) {
  const dsp::WheelTicksFrame ticks{.ticks = {0, 1, 2048, 4095}, .counter = 255};
  const CanFrame frame = dsp::encode(ticks);
  EXPECT_EQ(frame.id, dsp::kWheelTicksId);
  EXPECT_EQ(frame.length, 8);
  const auto decoded = dsp::decode_wheel_ticks(frame);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->ticks, ticks.ticks);
  EXPECT_EQ(decoded->counter, ticks.counter);
}

TEST(DspCodec, WheelTicksWrapAtTwelveBits) {
  const dsp::WheelTicksFrame ticks{.ticks = {4096, 4097, 8191, 12345}, .counter = 0};
  const auto decoded = dsp::decode_wheel_ticks(dsp::encode(ticks));
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->ticks, (std::array<std::uint16_t, 4>{0, 1, 4095, 12345 % 4096}));
}

TEST(DspCodec, SteeringRoundTripEveryWheelWithSign) {
  const dsp::SteeringFrame steering{.steering = {-2048, -1, 1, 2047}, .counter = 17};
  const auto decoded = dsp::decode_steering(dsp::encode(steering));
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->steering, steering.steering);
  EXPECT_EQ(decoded->counter, 17);
}

TEST(DspCodec, SteeringAnglesQuantiseToOneMilliradianAndSaturate) {
  EXPECT_EQ(dsp::steering_to_raw(0.1234), 123);
  EXPECT_EQ(dsp::steering_to_raw(-0.35), -350);
  EXPECT_EQ(dsp::steering_to_raw(5.0), 2047);
  EXPECT_EQ(dsp::steering_to_raw(-5.0), -2048);
  EXPECT_NEAR(dsp::steering_from_raw(dsp::steering_to_raw(0.4321)), 0.4321, 0.0005);
}

TEST(DspCodec, TimeStatusRoundTripIncludingTheTopOfTheCounter) {
  const dsp::TimeStatusFrame time_status{.time_us = 0xFFFFFFFFU, .status = 0xA5C3, .counter = 200};
  const auto decoded = dsp::decode_time_status(dsp::encode(time_status));
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->time_us, 0xFFFFFFFFU);
  EXPECT_EQ(decoded->status, 0xA5C3);
  EXPECT_EQ(decoded->counter, 200);
}

TEST(DspCodec, SampleEncodingWrapsTimeToThirtyTwoBitMicroseconds) {
  ravon::hal::WheelSample sample;
  sample.sequence = 300;  // counter 300 % 256 = 44
  sample.ticks = {5000, -1, 0, 4096};
  sample.steering_rad = {0.1, -0.1, 0.0, 0.2};
  sample.stamps.device = {.ticks = 5'000'000'123ULL, .ticks_per_second = 1'000'000'000, .counter_bits = 64};
  const auto frames = dsp::encode_sample(sample);
  const auto ticks = dsp::decode_wheel_ticks(frames[0]);
  const auto steering = dsp::decode_steering(frames[1]);
  const auto time_status = dsp::decode_time_status(frames[2]);
  ASSERT_TRUE(ticks && steering && time_status);
  EXPECT_EQ(ticks->counter, 44);
  EXPECT_EQ(ticks->ticks, (std::array<std::uint16_t, 4>{5000 - 4096, 4095, 0, 0}));
  EXPECT_EQ(steering->steering, (std::array<std::int16_t, 4>{100, -100, 0, 200}));
  EXPECT_EQ(time_status->time_us, static_cast<std::uint32_t>(5'000'000ULL % (1ULL << 32)));
}

TEST(DspCodec, RejectsWrongLength) {
  CanFrame frame = dsp::encode(dsp::WheelTicksFrame{});
  frame.length = 7;
  EXPECT_EQ(dsp::decode_wheel_ticks(frame).error(), dsp::Rejection::kWrongLength);
}

TEST(DspCodec, RejectsExtendedRemoteAndFdFrames) {
  for (int variant = 0; variant < 3; ++variant) {
    CanFrame frame = dsp::encode(dsp::TimeStatusFrame{});
    if (variant == 0) frame.extended = true;
    if (variant == 1) frame.remote = true;
    if (variant == 2) frame.fd = true;
    EXPECT_EQ(dsp::decode_time_status(frame).error(), dsp::Rejection::kWrongFormat) << variant;
  }
}

TEST(DspCodec, RejectsAnySingleBitFlip) {
  const CanFrame good = dsp::encode(dsp::SteeringFrame{.steering = {10, 20, 30, 40}, .counter = 9});
  for (int bit = 0; bit < 64; ++bit) {
    CanFrame bad = good;
    bad.data[bit / 8] = static_cast<std::uint8_t>(bad.data[bit / 8] ^ (1U << (bit % 8)));
    EXPECT_EQ(dsp::decode_steering(bad).error(), dsp::Rejection::kBadChecksum) << "bit " << bit;
  }
}

TEST(DspCodec, ChecksumCoversTheIdentifier) {
  CanFrame frame = dsp::encode(dsp::WheelTicksFrame{.ticks = {1, 2, 3, 4}, .counter = 5});
  frame.id = dsp::kSteeringId;  // same bytes under another identifier
  EXPECT_EQ(dsp::decode_steering(frame).error(), dsp::Rejection::kBadChecksum);
}

TEST(DspCodec, EachDecoderRefusesTheOtherMessages) {  // found by fuzz_dsp_codec's round-trip check
  const CanFrame ticks = dsp::encode(dsp::WheelTicksFrame{.ticks = {1, 2, 3, 4}, .counter = 5});
  EXPECT_EQ(dsp::decode_steering(ticks).error(), dsp::Rejection::kWrongIdentifier);
  EXPECT_EQ(dsp::decode_time_status(ticks).error(), dsp::Rejection::kWrongIdentifier);
  EXPECT_TRUE(dsp::decode_wheel_ticks(ticks).has_value());
}

namespace {

// An independent, bit-serial CRC-8/SAE-J1850 (MSB first, poly 0x1D, init 0xFF, xor-out 0xFF).
std::uint8_t bit_serial_crc(std::initializer_list<std::uint8_t> bytes) {
  std::uint8_t crc = 0xFF;
  for (const std::uint8_t byte : bytes) {
    for (int bit = 7; bit >= 0; --bit) {
      const bool feedback = ((crc >> 7) & 1U) != ((byte >> bit) & 1U);
      crc = static_cast<std::uint8_t>(crc << 1);
      if (feedback) crc ^= 0x1D;
    }
  }
  return static_cast<std::uint8_t>(crc ^ 0xFF);
}

}  // namespace

TEST(DspCodec, ChecksumIsCrc8SaeJ1850OverIdentifierAndPayload) {
  ASSERT_EQ(bit_serial_crc({'1', '2', '3', '4', '5', '6', '7', '8', '9'}),
            0x4B);  // the catalogued check value
  const std::uint8_t payload[7] = {0x10, 0x32, 0x54, 0x76, 0x98, 0xBA, 0xDC};
  EXPECT_EQ(ravon::drivers::can::checksum(0x182, payload),
            bit_serial_crc({0x82, 0x01, 0x10, 0x32, 0x54, 0x76, 0x98, 0xBA, 0xDC}));
}

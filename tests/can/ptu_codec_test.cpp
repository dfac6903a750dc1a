#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "drivers/can/frame_fields.hpp"
#include "drivers/can/ptu_protocol.hpp"

namespace can = ravon::drivers::can;
namespace ptu = ravon::drivers::can::ptu;
using ravon::hal::CanFrame;

namespace {

bool same_bytes(const CanFrame& a, const CanFrame& b) {
  return a.id == b.id && a.length == b.length && std::memcmp(a.data.data(), b.data.data(), a.length) == 0;
}

// A frame with `byte` set to `value` and a checksum that matches again, to reach the checks behind it.
CanFrame with_byte(CanFrame frame, std::size_t byte, std::uint8_t value) {
  frame.data[byte] = value;
  frame.data[7] = can::checksum(frame.id, frame.data.data());
  return frame;
}

std::vector<CanFrame> one_frame_of_each_message() {
  return {ptu::encode(ptu::JointAnglesFrame{.pan = -1234, .tilt = 567, .status = ptu::kMoving, .counter = 3}),
          ptu::encode(ptu::TimeStampFrame{.time_us = 123456,
                                          .command_counter = 9,
                                          .command_result = ptu::CommandResult::kAccepted,
                                          .counter = 3}),
          ptu::encode(ptu::CommandFrame{
              .mode = ptu::CommandMode::kVelocity, .pan = 100, .tilt = -100, .counter = 4})};
}

// Decodes `frame` with the decoder of its own identifier and gives only the rejection, if any.
std::optional<ptu::Rejection> rejection_of(const CanFrame& frame) {
  const auto error_of = [](const auto& decoded) -> std::optional<ptu::Rejection> {
    if (decoded) return std::nullopt;
    return decoded.error();
  };
  if (frame.id == ptu::kJointAnglesId) return error_of(ptu::decode_joint_angles(frame));
  if (frame.id == ptu::kTimeStampId) return error_of(ptu::decode_time_stamp(frame));
  return error_of(ptu::decode_command(frame));
}

}  // namespace

TEST(PtuCodec, JointAnglesRoundTripEveryFieldWithSign) {
  for (const ptu::JointAnglesFrame angles :
       {ptu::JointAnglesFrame{.pan = -32768, .tilt = 32767, .status = 0xFFFF, .counter = 255},
        ptu::JointAnglesFrame{
            .pan = 1, .tilt = -1, .status = ptu::kAtLimit | ptu::kRestarted, .counter = 0}}) {
    const CanFrame frame = ptu::encode(angles);
    EXPECT_EQ(frame.id, ptu::kJointAnglesId);
    EXPECT_EQ(frame.length, 8);
    const auto decoded = ptu::decode_joint_angles(frame);
    ASSERT_TRUE(decoded);
    EXPECT_EQ(decoded->pan, angles.pan);
    EXPECT_EQ(decoded->tilt, angles.tilt);
    EXPECT_EQ(decoded->status, angles.status);
    EXPECT_EQ(decoded->counter, angles.counter);
    EXPECT_TRUE(same_bytes(ptu::encode(*decoded), frame));
  }
}

TEST(PtuCodec, TimeStampRoundTripIncludingTheTopOfTheCounter) {
  const ptu::TimeStampFrame time_stamp{.time_us = 0xFFFFFFFFU,
                                       .command_counter = 201,
                                       .command_result = ptu::CommandResult::kRateTooHigh,
                                       .counter = 77};
  const CanFrame frame = ptu::encode(time_stamp);
  EXPECT_EQ(frame.id, ptu::kTimeStampId);
  const auto decoded = ptu::decode_time_stamp(frame);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->time_us, 0xFFFFFFFFU);
  EXPECT_EQ(decoded->command_counter, 201);
  EXPECT_EQ(decoded->command_result, ptu::CommandResult::kRateTooHigh);
  EXPECT_EQ(decoded->counter, 77);
  EXPECT_TRUE(same_bytes(ptu::encode(*decoded), frame));
}

TEST(PtuCodec, TimeStampPassesUnknownCommandResultsOnAsTheyCame) {
  const auto decoded = ptu::decode_time_stamp(
      ptu::encode(ptu::TimeStampFrame{.command_result = static_cast<ptu::CommandResult>(42)}));
  ASSERT_TRUE(decoded);
  EXPECT_EQ(static_cast<int>(decoded->command_result), 42);
}

TEST(PtuCodec, CommandRoundTripInEveryMode) {
  for (const auto mode :
       {ptu::CommandMode::kPosition, ptu::CommandMode::kVelocity, ptu::CommandMode::kStop}) {
    const ptu::CommandFrame command{.mode = mode, .pan = -32768, .tilt = 32767, .counter = 12};
    const CanFrame frame = ptu::encode(command);
    EXPECT_EQ(frame.id, ptu::kCommandId);
    EXPECT_EQ(frame.data[5], 0) << "reserved";
    const auto decoded = ptu::decode_command(frame);
    ASSERT_TRUE(decoded);
    EXPECT_EQ(decoded->mode, mode);
    EXPECT_EQ(decoded->pan, -32768);
    EXPECT_EQ(decoded->tilt, 32767);
    EXPECT_EQ(decoded->counter, 12);
    EXPECT_TRUE(same_bytes(ptu::encode(*decoded), frame));
  }
}

TEST(PtuCodec, AnglesQuantiseToOneHundredthOfADegreeAndSaturate) {
  EXPECT_EQ(ptu::degrees_to_raw(12.344), 1234);
  EXPECT_EQ(ptu::degrees_to_raw(-45.678), -4568);
  EXPECT_EQ(ptu::degrees_to_raw(400.0), 32767);
  EXPECT_EQ(ptu::degrees_to_raw(-400.0), -32768);
  EXPECT_EQ(ptu::degrees_to_raw(std::numeric_limits<double>::infinity()), 32767);
  EXPECT_EQ(ptu::degrees_to_raw(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_DOUBLE_EQ(ptu::degrees_from_raw(32767), ptu::kMaxDegrees);
  EXPECT_DOUBLE_EQ(ptu::degrees_from_raw(-32768), ptu::kMinDegrees);
  EXPECT_NEAR(ptu::degrees_from_raw(ptu::degrees_to_raw(-98.765)), -98.765, 0.005);
}

TEST(PtuCodec, RadiansGoThroughTheSameQuantisation) {
  EXPECT_EQ(ptu::radians_to_raw(std::numbers::pi / 2), 9000);
  EXPECT_EQ(ptu::radians_to_raw(-std::numbers::pi), -18000);
  EXPECT_EQ(ptu::radians_to_raw(10.0), 32767);  // 573 degrees
  EXPECT_NEAR(ptu::radians_from_raw(4500), std::numbers::pi / 4, 1e-12);
}

TEST(PtuCodec, SampleEncodingConvertsRadiansAndWrapsTimeToThirtyTwoBitMicroseconds) {
  ravon::hal::HeadJointSample sample;
  sample.sequence = 300;  // counter 300 % 256 = 44
  sample.pan_rad = std::numbers::pi / 6;
  sample.tilt_rad = -0.5;
  sample.status = ptu::kMoving | ptu::kTiltFault;
  sample.stamps.device = {.ticks = 5'000'000'123ULL, .ticks_per_second = 1'000'000'000, .counter_bits = 64};
  const auto frames = ptu::encode_sample(sample);
  const auto angles = ptu::decode_joint_angles(frames[0]);
  const auto time_stamp = ptu::decode_time_stamp(frames[1]);
  ASSERT_TRUE(angles && time_stamp);
  EXPECT_EQ(angles->counter, 44);
  EXPECT_EQ(time_stamp->counter, 44);
  EXPECT_EQ(angles->pan, 3000);
  EXPECT_EQ(angles->tilt, std::lround(-0.5 * 180 / std::numbers::pi * 100));
  EXPECT_EQ(angles->status, ptu::kMoving | ptu::kTiltFault);
  EXPECT_EQ(time_stamp->time_us, static_cast<std::uint32_t>(5'000'000ULL % (1ULL << 32)));
  EXPECT_EQ(time_stamp->command_result, ptu::CommandResult::kNoCommandYet);
}

TEST(PtuCodec, SampleEncodingSaturatesAnglesBeyondTheRange) {
  ravon::hal::HeadJointSample sample;
  sample.pan_rad = 100.0;
  sample.tilt_rad = -100.0;
  const auto angles = ptu::decode_joint_angles(ptu::encode_sample(sample)[0]);
  ASSERT_TRUE(angles);
  EXPECT_EQ(angles->pan, 32767);
  EXPECT_EQ(angles->tilt, -32768);
}

TEST(PtuCodec, RejectsWrongLength) {
  for (auto frame : one_frame_of_each_message()) {
    frame.length = 7;
    EXPECT_EQ(rejection_of(frame), ptu::Rejection::kWrongLength) << frame.id;
  }
}

TEST(PtuCodec, RejectsExtendedRemoteAndFdFrames) {
  for (const auto& good : one_frame_of_each_message()) {
    for (int variant = 0; variant < 3; ++variant) {
      CanFrame frame = good;
      if (variant == 0) frame.extended = true;
      if (variant == 1) frame.remote = true;
      if (variant == 2) frame.fd = true;
      EXPECT_EQ(rejection_of(frame), ptu::Rejection::kWrongFormat) << frame.id << " variant " << variant;
    }
  }
}

TEST(PtuCodec, RejectsAnySingleBitFlipOfEveryMessage) {
  for (const auto& good : one_frame_of_each_message()) {
    for (int bit = 0; bit < 64; ++bit) {
      CanFrame bad = good;
      bad.data[bit / 8] = static_cast<std::uint8_t>(bad.data[bit / 8] ^ (1U << (bit % 8)));
      EXPECT_EQ(rejection_of(bad), ptu::Rejection::kBadChecksum) << good.id << " bit " << bit;
    }
  }
}

TEST(PtuCodec, ChecksumChangesWithAnyBitOfIdentifierOrPayload) {
  const std::uint8_t payload[7] = {0x10, 0x32, 0x54, 0x76, 0x98, 0xBA, 0xDC};
  const auto reference = can::checksum(ptu::kTimeStampId, payload);
  for (int bit = 0; bit < 11; ++bit)
    EXPECT_NE(can::checksum(ptu::kTimeStampId ^ (1U << bit), payload), reference) << "id bit " << bit;
  for (int bit = 0; bit < 56; ++bit) {
    std::uint8_t flipped[7];
    std::memcpy(flipped, payload, sizeof flipped);
    flipped[bit / 8] = static_cast<std::uint8_t>(flipped[bit / 8] ^ (1U << (bit % 8)));
    EXPECT_NE(can::checksum(ptu::kTimeStampId, flipped), reference) << "payload bit " << bit;
  }
}

TEST(PtuCodec, EachDecoderRefusesTheOtherMessages) {
  const auto frames = one_frame_of_each_message();
  EXPECT_EQ(ptu::decode_time_stamp(frames[0]).error(), ptu::Rejection::kWrongIdentifier);
  EXPECT_EQ(ptu::decode_command(frames[0]).error(), ptu::Rejection::kWrongIdentifier);
  EXPECT_EQ(ptu::decode_joint_angles(frames[1]).error(), ptu::Rejection::kWrongIdentifier);
  EXPECT_EQ(ptu::decode_command(frames[1]).error(), ptu::Rejection::kWrongIdentifier);
  EXPECT_EQ(ptu::decode_joint_angles(frames[2]).error(), ptu::Rejection::kWrongIdentifier);
  EXPECT_EQ(ptu::decode_time_stamp(frames[2]).error(), ptu::Rejection::kWrongIdentifier);
}

TEST(PtuCodec, RefusesACommandWhoseReservedByteIsSet) {
  const CanFrame good = ptu::encode(ptu::CommandFrame{.mode = ptu::CommandMode::kPosition, .counter = 1});
  for (const std::uint8_t reserved : std::array<std::uint8_t, 3>{0x01, 0x80, 0xFF})
    EXPECT_EQ(ptu::decode_command(with_byte(good, 5, reserved)).error(), ptu::Rejection::kReservedNotZero);
}

TEST(PtuCodec, RefusesACommandOfAnUnknownMode) {
  const CanFrame good = ptu::encode(ptu::CommandFrame{.mode = ptu::CommandMode::kStop, .counter = 1});
  for (const std::uint8_t mode : std::array<std::uint8_t, 3>{3, 0x80, 0xFF})
    EXPECT_EQ(ptu::decode_command(with_byte(good, 0, mode)).error(), ptu::Rejection::kUnknownMode);
}

TEST(PtuCodec, EveryRejectionHasItsOwnName) {
  std::set<std::string> names;
  for (std::size_t reason = 0; reason < ptu::kRejectionCount; ++reason)
    names.insert(ptu::to_string(static_cast<ptu::Rejection>(reason)));
  EXPECT_EQ(names.size(), ptu::kRejectionCount);
  EXPECT_EQ(names.count("unknown"), 0U);
}

#include "drivers/can/ptu_decoder.hpp"

#include <gtest/gtest.h>

#include <array>
#include <numbers>
#include <vector>

#include "drivers/can/dsp_protocol.hpp"

namespace dsp = ravon::drivers::can::dsp;
namespace ptu = ravon::drivers::can::ptu;
using ravon::drivers::can::PtuDecoder;
using ravon::drivers::can::PtuDecoderConfig;
using ravon::hal::CanFrame;
using ravon::hal::HeadJointSample;

namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
constexpr double kHalfStepDeg = 0.005;  // half of the 0.01 degree a bit stands for

HeadJointSample sample_at(std::uint32_t sequence, double pan_deg, double tilt_deg, std::uint64_t time_us,
                          std::uint16_t status = 0) {
  HeadJointSample sample;
  sample.sequence = sequence;
  sample.pan_rad = pan_deg * kRadiansPerDegree;
  sample.tilt_rad = tilt_deg * kRadiansPerDegree;
  sample.status = status;
  sample.stamps.device = {.ticks = time_us, .ticks_per_second = 1'000'000, .counter_bits = 32};
  sample.stamps.host_arrival.ns = static_cast<std::int64_t>(time_us) * 1000 + 7;
  return sample;
}

// The frames of one sample as they arrive: the second 100 ns after the first.
std::array<CanFrame, 2> frames_of(const HeadJointSample& sample) {
  auto frames = ptu::encode_sample(sample);
  frames[0].received = sample.stamps.host_arrival;
  frames[1].received.ns = sample.stamps.host_arrival.ns + 100;
  return frames;
}

// Feeds every frame of `samples` and returns the samples the decoder delivered.
std::vector<HeadJointSample> feed(PtuDecoder& decoder, const std::vector<HeadJointSample>& samples) {
  std::vector<HeadJointSample> out;
  for (const auto& sample : samples) {
    for (const auto& frame : frames_of(sample)) {
      if (auto result = decoder.push(frame); result.sample) out.push_back(*result.sample);
    }
  }
  return out;
}

double pan_deg(const HeadJointSample& sample) {
  return sample.pan_rad / kRadiansPerDegree;
}

double tilt_deg(const HeadJointSample& sample) {
  return sample.tilt_rad / kRadiansPerDegree;
}

}  // namespace

TEST(PtuDecoder, DeliversAStreamOfSamplesWithTheirAnglesSequenceAndStamps) {
  PtuDecoder decoder;
  std::vector<HeadJointSample> samples;
  for (std::uint32_t i = 0; i < 300; ++i) {  // 3 s at 100 Hz, the counter wraps once
    const double t = i * 0.01;
    samples.push_back(sample_at(i, -30.0 + 50.0 * t, 10.0 - 31.4159 * t, 1000 + 10'000ULL * i, ptu::kMoving));
  }
  const auto out = feed(decoder, samples);
  ASSERT_EQ(out.size(), samples.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_NEAR(pan_deg(out[i]), pan_deg(samples[i]), kHalfStepDeg + 1e-9) << i;
    EXPECT_NEAR(tilt_deg(out[i]), tilt_deg(samples[i]), kHalfStepDeg + 1e-9) << i;
    EXPECT_EQ(out[i].sequence, i);
    EXPECT_EQ(out[i].status, ptu::kMoving);
    EXPECT_EQ(out[i].stamps.device.ticks, samples[i].stamps.device.ticks);
    EXPECT_EQ(out[i].stamps.host_arrival, samples[i].stamps.host_arrival) << "the first frame's stamp";
  }
  EXPECT_EQ(out[0].stamps.device.ticks_per_second, 1'000'000U);
  EXPECT_EQ(out[0].stamps.device.counter_bits, 32);
  EXPECT_EQ(decoder.statistics().frames, 600U);
  EXPECT_EQ(decoder.statistics().samples, 300U);
  EXPECT_EQ(decoder.statistics().missed_samples, 0U);
  EXPECT_EQ(decoder.statistics().rejected_total(), 0U);
}

TEST(PtuDecoder, AMissingFrameRefusesItsSampleAndTheNextOneStillDecodes) {
  PtuDecoder decoder;
  std::vector<std::array<CanFrame, 2>> frames;
  for (std::uint32_t i = 0; i < 5; ++i)
    frames.push_back(frames_of(sample_at(i, 1.0 * i, 0, 1000 + 10'000ULL * i)));

  EXPECT_FALSE(decoder.push(frames[0][0]).rejection);
  EXPECT_TRUE(decoder.push(frames[0][1]).sample);
  // Sample 1 lost its angles frame: its time stamp closes nothing.
  EXPECT_EQ(decoder.push(frames[1][1]).rejection, ptu::Rejection::kIncompleteSample);
  EXPECT_FALSE(decoder.push(frames[2][0]).rejection);
  const auto second = decoder.push(frames[2][1]).sample;
  ASSERT_TRUE(second);
  EXPECT_NEAR(pan_deg(*second), 2.0, kHalfStepDeg);
  // Sample 3 lost its time stamp: the next angles frame abandons it.
  EXPECT_FALSE(decoder.push(frames[3][0]).rejection);
  EXPECT_EQ(decoder.push(frames[4][0]).rejection, ptu::Rejection::kIncompleteSample);
  const auto third = decoder.push(frames[4][1]).sample;
  ASSERT_TRUE(third);
  EXPECT_NEAR(pan_deg(*third), 4.0, kHalfStepDeg);
  EXPECT_EQ(third->sequence, 4U);

  EXPECT_EQ(decoder.statistics().rejected_by(ptu::Rejection::kIncompleteSample), 2U);
  EXPECT_EQ(decoder.statistics().missed_samples, 2U);
  EXPECT_EQ(decoder.statistics().samples, 3U);
}

TEST(PtuDecoder, RefusesATimeStampOfAnotherSample) {
  PtuDecoder decoder;
  const auto a = frames_of(sample_at(1, 0, 0, 1000));
  const auto b = frames_of(sample_at(2, 0, 0, 11000));
  EXPECT_FALSE(decoder.push(a[0]).rejection);
  EXPECT_EQ(decoder.push(b[1]).rejection, ptu::Rejection::kIncompleteSample);
  EXPECT_EQ(decoder.push(a[1]).rejection, ptu::Rejection::kIncompleteSample)
      << "the pending sample was dropped";
  EXPECT_EQ(decoder.statistics().samples, 0U);
}

TEST(PtuDecoder, CountsCounterGapsAsMissedSamplesAndKeepsTheSequence) {
  PtuDecoder decoder;
  const auto out =
      feed(decoder, {sample_at(0, 0, 0, 1000), sample_at(4, 1, 1, 41000), sample_at(5, 1.5, 1.5, 51000)});
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(decoder.statistics().missed_samples, 3U);
  EXPECT_EQ(out[1].sequence, 4U);
  EXPECT_EQ(out[2].sequence, 5U);
  EXPECT_EQ(decoder.statistics().rejected_total(), 0U);
}

TEST(PtuDecoder, CounterGapAcrossItsWrapIsMeasuredModulo256) {
  PtuDecoder decoder;
  const auto out = feed(decoder, {sample_at(254, 0, 0, 1000), sample_at(257, 0, 0, 31000)});
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(decoder.statistics().missed_samples, 2U);
  EXPECT_EQ(out[1].sequence, 3U);
}

TEST(PtuDecoder, RefusesDuplicates) {
  PtuDecoder decoder;
  const auto out = feed(decoder, {sample_at(7, 0, 0, 1000), sample_at(7, 0, 0, 11000)});
  EXPECT_EQ(out.size(), 1U);
  EXPECT_EQ(decoder.statistics().rejected_by(ptu::Rejection::kDuplicateSample), 1U);
}

TEST(PtuDecoder, CountsTimeStampWrapsAndGoesOn) {
  PtuDecoder decoder;
  const std::uint64_t top = (1ULL << 32) - 15000;
  const auto out = feed(decoder, {sample_at(0, 0, 0, top), sample_at(1, 0.5, 0, top + 10000),
                                  sample_at(2, 1.0, 0, top + 20000), sample_at(3, 1.5, 0, top + 30000)});
  ASSERT_EQ(out.size(), 4U);
  EXPECT_EQ(out[2].stamps.device.ticks, 5000U);  // raw: the time layer unwraps
  EXPECT_EQ(out[3].stamps.device.ticks, 15000U);
  EXPECT_NEAR(pan_deg(out[3]), 1.5, kHalfStepDeg);
  EXPECT_EQ(decoder.statistics().time_wraps, 1U);
  EXPECT_EQ(decoder.statistics().rejected_total(), 0U);
}

TEST(PtuDecoder, RefusesTimeThatStandsStillOrStepsBackALittle) {
  PtuDecoder decoder;
  const auto out = feed(decoder, {sample_at(0, 0, 0, 500'000), sample_at(1, 0, 0, 500'000),
                                  sample_at(2, 0, 0, 400'000), sample_at(3, 0, 0, 530'000)});
  EXPECT_EQ(out.size(), 2U);
  EXPECT_EQ(decoder.statistics().rejected_by(ptu::Rejection::kTimeNotAdvancing), 2U);
  EXPECT_EQ(decoder.statistics().restarts, 0U);
}

TEST(PtuDecoder, RestartFlagTakesANewBaselineWithoutARefusal) {
  PtuDecoder decoder;
  const auto out = feed(decoder, {sample_at(10, 20, 5, 90'000), sample_at(0, -40, 0, 500, ptu::kRestarted),
                                  sample_at(1, -39.5, 0, 10'500)});
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(decoder.statistics().restarts, 1U);
  EXPECT_EQ(decoder.statistics().rejected_total(), 0U);
  EXPECT_NE(out[1].status & ptu::kRestarted, 0);
  EXPECT_NEAR(pan_deg(out[1]), -40, kHalfStepDeg);
  EXPECT_EQ(out[1].sequence, 1U);
  EXPECT_EQ(out[2].sequence, 2U);
}

TEST(PtuDecoder, RestartFlagOnTheFirstSampleIsNoRestart) {
  PtuDecoder decoder;
  const auto out = feed(decoder, {sample_at(0, 0, 0, 500, ptu::kRestarted), sample_at(1, 0, 0, 10'500)});
  EXPECT_EQ(out.size(), 2U);
  EXPECT_EQ(decoder.statistics().restarts, 0U);
}

TEST(PtuDecoder, TimeFarBackWithACounterThatDoesNotFollowIsARestartWhoseFlagWasLost) {
  PtuDecoder decoder;
  // The unit ran for 5 s (counter 57), restarted; its flagged sample (counter 0) never arrived.
  const auto out = feed(decoder, {sample_at(57, 20, 5, 5'000'000), sample_at(1, -40, 0, 20'000),
                                  sample_at(2, -39.8, 0, 30'000)});
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(decoder.statistics().restarts, 1U);
  EXPECT_EQ(decoder.statistics().rejected_total(), 0U);
  EXPECT_NEAR(pan_deg(out[2]), -39.8, kHalfStepDeg);
}

TEST(PtuDecoder, TimeFarBackWithTheNextCounterIsRefusedNotARestart) {
  PtuDecoder decoder;
  const auto out = feed(decoder, {sample_at(0, 0, 0, 5'000'000), sample_at(1, 0, 0, 1'000),
                                  sample_at(3, 0, 0, 4'500'000), sample_at(4, 0, 0, 5'040'000)});
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(decoder.statistics().rejected_by(ptu::Rejection::kTimeNotAdvancing), 2U)
      << "far back with the next counter, and half a second back with a gap";
  EXPECT_EQ(decoder.statistics().restarts, 0U);
  EXPECT_EQ(out[1].stamps.device.ticks, 5'040'000U);
}

TEST(PtuDecoder, RefusesAJointFasterThanTheUnitCanTurnAndKeepsTheOldBaseline) {
  PtuDecoder decoder;  // 120 degrees per second: 1.2 degrees in 10 ms, plus 0.05
  const auto out = feed(
      decoder, {sample_at(0, 0, 0, 1000), sample_at(1, 1.24, -1.24, 11000), sample_at(2, 2.50, -1.24, 21000),
                sample_at(3, 1.24, 1.30, 31000), sample_at(4, 3.5, 0.10, 41000)});
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(decoder.statistics().rejected_by(ptu::Rejection::kImpossibleJump), 2U);
  EXPECT_NEAR(pan_deg(out[1]), 1.24, kHalfStepDeg);
  EXPECT_NEAR(pan_deg(out[2]), 3.5, kHalfStepDeg) << "2.26 degrees in the 30 ms since the baseline";
  EXPECT_EQ(out[2].sequence, 4U);
}

TEST(PtuDecoder, MaxJointRateIsConfigured) {
  PtuDecoder decoder(PtuDecoderConfig{.max_joint_rate_deg_per_s = 10.0});
  const auto out = feed(decoder, {sample_at(0, 0, 0, 1000), sample_at(1, 0, 0.5, 11000)});
  EXPECT_EQ(out.size(), 1U);
  EXPECT_EQ(decoder.statistics().rejected_by(ptu::Rejection::kImpossibleJump), 1U);
}

TEST(PtuDecoder, DspAndCommandFramesInterleavedAreForeignAndChangeNothing) {
  std::vector<HeadJointSample> samples;
  for (std::uint32_t i = 0; i < 20; ++i)
    samples.push_back(sample_at(i, 0.3 * i, -0.2 * i, 1000 + 10'000ULL * i));
  PtuDecoder quiet;
  const auto expected = feed(quiet, samples);

  PtuDecoder busy;
  std::vector<HeadJointSample> out;
  std::uint64_t others = 0;
  for (std::uint32_t i = 0; i < samples.size(); ++i) {
    ravon::hal::WheelSample wheels;
    wheels.sequence = i;
    wheels.stamps.device = samples[i].stamps.device;
    const auto dsp_frames = dsp::encode_sample(wheels);
    const auto command = ptu::encode(ptu::CommandFrame{.mode = ptu::CommandMode::kPosition,
                                                       .pan = 1000,
                                                       .tilt = -1000,
                                                       .counter = static_cast<std::uint8_t>(i)});
    for (const auto& frame : frames_of(samples[i])) {
      for (const auto& other : {dsp_frames[0], command, dsp_frames[1], dsp_frames[2]}) {
        const auto result = busy.push(other);
        EXPECT_FALSE(result.sample || result.rejection);
        ++others;
      }
      if (auto result = busy.push(frame); result.sample) out.push_back(*result.sample);
    }
  }
  ASSERT_EQ(out.size(), expected.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].pan_rad, expected[i].pan_rad);
    EXPECT_EQ(out[i].tilt_rad, expected[i].tilt_rad);
    EXPECT_EQ(out[i].sequence, expected[i].sequence);
    EXPECT_EQ(out[i].stamps.device, expected[i].stamps.device);
  }
  EXPECT_EQ(busy.statistics().foreign_frames, others);
  EXPECT_EQ(busy.statistics().frames, quiet.statistics().frames);
  EXPECT_EQ(busy.statistics().rejected_total(), 0U);
  EXPECT_EQ(busy.statistics().last_command_result, ptu::CommandResult::kNoCommandYet)
      << "the host's own commands are no acknowledgement";
}

TEST(PtuDecoder, StartsOverAfterRepeatedRefusals) {
  PtuDecoder decoder(PtuDecoderConfig{.max_joint_rate_deg_per_s = 120.0, .resync_after_rejections = 2});
  const auto out =
      feed(decoder, {sample_at(0, 0, 0, 1000), sample_at(1, 50, 0, 11000), sample_at(2, 50.5, 0, 21000),
                     sample_at(3, 51, 0, 31000), sample_at(4, 51.5, 0, 41000)});
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(decoder.statistics().rejected_by(ptu::Rejection::kImpossibleJump), 2U);
  EXPECT_EQ(decoder.statistics().resyncs, 1U);
  EXPECT_NEAR(pan_deg(out[1]), 51, kHalfStepDeg);  // the new baseline
  EXPECT_EQ(out[1].sequence, 3U);
  EXPECT_NEAR(pan_deg(out[2]), 51.5, kHalfStepDeg);  // measured from it
}

TEST(PtuDecoder, ByDefaultStartsOverAfterThreeRefusals) {
  PtuDecoder decoder;
  std::vector<HeadJointSample> samples = {sample_at(0, 0, 0, 1000)};
  for (std::uint32_t i = 1; i <= 4; ++i) samples.push_back(sample_at(i, 90, 0, 1000 + 10'000ULL * i));
  const auto out = feed(decoder, samples);
  EXPECT_EQ(out.size(), 2U);
  EXPECT_EQ(decoder.statistics().rejected_by(ptu::Rejection::kImpossibleJump), 3U);
  EXPECT_EQ(decoder.statistics().resyncs, 1U);
}

TEST(PtuDecoder, KeepsTheLastCommandAcknowledgementEvenFromARefusedSample) {
  PtuDecoder decoder;
  EXPECT_EQ(decoder.statistics().last_command_result, ptu::CommandResult::kNoCommandYet);
  const auto angles = ptu::encode(ptu::JointAnglesFrame{.counter = 5});
  const auto acknowledgement = [](std::uint8_t command, ptu::CommandResult result, std::uint8_t counter) {
    return ptu::encode(ptu::TimeStampFrame{
        .time_us = 1000, .command_counter = command, .command_result = result, .counter = counter});
  };
  decoder.push(angles);
  EXPECT_TRUE(decoder.push(acknowledgement(17, ptu::CommandResult::kBeyondJointLimits, 5)).sample);
  EXPECT_EQ(decoder.statistics().last_command_counter, 17);
  EXPECT_EQ(decoder.statistics().last_command_result, ptu::CommandResult::kBeyondJointLimits);

  EXPECT_EQ(decoder.push(acknowledgement(18, ptu::CommandResult::kAccepted, 6)).rejection,
            ptu::Rejection::kIncompleteSample);
  EXPECT_EQ(decoder.statistics().last_command_counter, 18);
  EXPECT_EQ(decoder.statistics().last_command_result, ptu::CommandResult::kAccepted);

  auto corrupt = acknowledgement(19, ptu::CommandResult::kRateTooHigh, 7);
  corrupt.data[4] ^= 0x01;
  EXPECT_EQ(decoder.push(corrupt).rejection, ptu::Rejection::kBadChecksum);
  EXPECT_EQ(decoder.statistics().last_command_counter, 18) << "a corrupt frame acknowledges nothing";
}

TEST(PtuDecoder, CountsFrameLevelRejectionsByReasonAndNeverUsesThem) {
  PtuDecoder decoder;
  const auto frames = frames_of(sample_at(1, 5, 5, 1000));
  auto corrupt = frames[0];
  corrupt.data[0] ^= 0x01;
  auto short_frame = frames[1];
  short_frame.length = 6;
  auto extended = frames[0];
  extended.extended = true;
  EXPECT_EQ(decoder.push(corrupt).rejection, ptu::Rejection::kBadChecksum);
  EXPECT_EQ(decoder.push(short_frame).rejection, ptu::Rejection::kWrongLength);
  EXPECT_EQ(decoder.push(extended).rejection, ptu::Rejection::kWrongFormat);
  EXPECT_EQ(decoder.push(frames[1]).rejection, ptu::Rejection::kIncompleteSample);
  EXPECT_EQ(decoder.statistics().rejected_by(ptu::Rejection::kBadChecksum), 1U);
  EXPECT_EQ(decoder.statistics().rejected_by(ptu::Rejection::kWrongLength), 1U);
  EXPECT_EQ(decoder.statistics().rejected_by(ptu::Rejection::kWrongFormat), 1U);
  EXPECT_EQ(decoder.statistics().rejected_total(), 4U);
  EXPECT_EQ(decoder.statistics().samples, 0U);
}

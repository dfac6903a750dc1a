#include "drivers/can/dsp_decoder.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace dsp = ravon::drivers::can::dsp;
using ravon::drivers::can::DspDecoder;
using ravon::drivers::can::DspDecoderConfig;
using ravon::hal::CanFrame;
using ravon::hal::WheelSample;

namespace {

WheelSample sample_at(std::uint32_t sequence, std::array<std::int64_t, 4> ticks, std::uint64_t time_us) {
  WheelSample sample;
  sample.sequence = sequence;
  sample.ticks = ticks;
  sample.stamps.device = {.ticks = time_us, .ticks_per_second = 1'000'000, .counter_bits = 32};
  sample.stamps.host_arrival.ns = static_cast<std::int64_t>(time_us) * 1000 + 7;
  return sample;
}

// Feeds every frame of `samples` and returns the samples the decoder delivered.
std::vector<WheelSample> feed(DspDecoder& decoder, const std::vector<WheelSample>& samples) {
  std::vector<WheelSample> out;
  for (const auto& sample : samples) {
    auto frames = dsp::encode_sample(sample);
    for (auto& frame : frames) {
      frame.received = sample.stamps.host_arrival;
      if (auto result = decoder.push(frame); result.sample) out.push_back(*result.sample);
    }
  }
  return out;
}

}  // namespace

TEST(DspDecoder, DeliversSamplesWithRawDspTimeAndHostStamp) {
  DspDecoder decoder;
  const auto out = feed(decoder, {sample_at(0, {0, 0, 0, 0}, 1000), sample_at(1, {10, -10, 20, -20}, 11000)});
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(out[1].ticks, (std::array<std::int64_t, 4>{10, -10, 20, -20}));
  EXPECT_EQ(out[1].stamps.device.ticks, 11000U);
  EXPECT_EQ(out[1].stamps.device.ticks_per_second, 1'000'000U);
  EXPECT_EQ(out[1].stamps.device.counter_bits, 32);
  EXPECT_EQ(out[1].stamps.host_arrival.ns, 11000 * 1000 + 7);
  EXPECT_EQ(decoder.statistics().samples, 2U);
  EXPECT_EQ(decoder.statistics().rejected_total(), 0U);
}

TEST(DspDecoder, UnwrapsTicksAcrossTheTwelveBitWrapBothWays) {
  DspDecoder decoder;
  std::vector<WheelSample> samples;
  for (std::uint32_t i = 0; i < 40; ++i) {
    const std::int64_t t = 4000 + 300 * static_cast<std::int64_t>(i);  // passes 4096, 8192, ...
    samples.push_back(sample_at(i, {t, -t, 2 * t / 3, 0}, 1000 + 10'000ULL * i));
  }
  const auto out = feed(decoder, samples);
  ASSERT_EQ(out.size(), samples.size());
  EXPECT_EQ(out.back().ticks[0], 300 * 39);
  EXPECT_EQ(out.back().ticks[1], -300 * 39);
  EXPECT_EQ(out.back().ticks[2], 2 * (4000 + 300 * 39) / 3 - 2 * 4000 / 3);
  EXPECT_GE(decoder.statistics().tick_wraps, 2U * 2U);
}

TEST(DspDecoder, CountsTimeStampWraps) {
  DspDecoder decoder;
  const std::uint64_t top = (1ULL << 32) - 5000;
  const auto out =
      feed(decoder, {sample_at(0, {}, top), sample_at(1, {}, top + 10000), sample_at(2, {}, top + 20000)});
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(out[1].stamps.device.ticks, 5000U);  // raw: the time layer unwraps
  EXPECT_EQ(decoder.statistics().time_wraps, 1U);
}

TEST(DspDecoder, CountsCounterGapsAsMissedSamplesAndKeepsTheSequence) {
  DspDecoder decoder;
  const auto out = feed(decoder, {sample_at(0, {}, 1000), sample_at(4, {40, 40, 40, 40}, 41000),
                                  sample_at(5, {50, 50, 50, 50}, 51000)});
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(decoder.statistics().missed_samples, 3U);
  EXPECT_EQ(out[1].sequence, 4U);
  EXPECT_EQ(out[2].ticks[0], 50);
}

TEST(DspDecoder, CounterGapAcrossItsWrapIsMeasuredModulo256) {
  DspDecoder decoder;
  const auto out = feed(decoder, {sample_at(254, {}, 1000), sample_at(257, {}, 31000)});
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(decoder.statistics().missed_samples, 2U);
}

TEST(DspDecoder, RefusesImpossibleTickJumpsAndKeepsTheOldBaseline) {
  DspDecoder decoder(DspDecoderConfig{.max_ticks_per_sample = 100, .resync_after_rejections = 3});
  const auto out = feed(decoder, {sample_at(0, {0, 0, 0, 0}, 1000), sample_at(1, {0, 1500, 0, 0}, 11000),
                                  sample_at(2, {20, 20, 20, 20}, 21000)});
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(decoder.statistics().rejected_by(dsp::Rejection::kImpossibleTickJump), 1U);
  EXPECT_EQ(out[1].ticks[1], 20);  // measured from sample 0, the jump never used
}

TEST(DspDecoder, StartsOverAfterRepeatedRefusals) {
  DspDecoder decoder(DspDecoderConfig{.max_ticks_per_sample = 100, .resync_after_rejections = 2});
  const auto out = feed(decoder, {sample_at(0, {0, 0, 0, 0}, 1000), sample_at(1, {1000, 0, 0, 0}, 11000),
                                  sample_at(2, {1010, 0, 0, 0}, 21000), sample_at(3, {1020, 0, 0, 0}, 31000),
                                  sample_at(4, {1030, 0, 0, 0}, 41000)});
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(decoder.statistics().resyncs, 1U);
  EXPECT_EQ(out[1].ticks[0], 0);   // the new baseline adds no motion
  EXPECT_EQ(out[2].ticks[0], 10);  // and motion resumes from it
}

TEST(DspDecoder, RefusesTimeThatDoesNotAdvance) {
  DspDecoder decoder;
  const auto out = feed(decoder, {sample_at(0, {}, 50000), sample_at(1, {}, 50000), sample_at(2, {}, 40000),
                                  sample_at(3, {}, 70000)});
  EXPECT_EQ(out.size(), 2U);
  EXPECT_EQ(decoder.statistics().rejected_by(dsp::Rejection::kTimeNotAdvancing), 2U);
}

TEST(DspDecoder, RefusesDuplicates) {
  DspDecoder decoder;
  const auto out = feed(decoder, {sample_at(7, {}, 1000), sample_at(7, {}, 11000)});
  EXPECT_EQ(out.size(), 1U);
  EXPECT_EQ(decoder.statistics().rejected_by(dsp::Rejection::kDuplicateSample), 1U);
}

TEST(DspDecoder, RefusesIncompleteOrMixedSamples) {
  DspDecoder decoder;
  const auto a = dsp::encode_sample(sample_at(1, {}, 1000));
  const auto b = dsp::encode_sample(sample_at(2, {}, 2000));
  EXPECT_FALSE(decoder.push(a[0]).rejection);
  EXPECT_EQ(decoder.push(b[1]).rejection, dsp::Rejection::kIncompleteSample);  // steering of another sample
  EXPECT_EQ(decoder.push(a[2]).rejection, dsp::Rejection::kIncompleteSample);  // time with nothing pending
  EXPECT_FALSE(decoder.push(b[0]).rejection);
  EXPECT_EQ(decoder.push(b[0]).rejection, dsp::Rejection::kIncompleteSample);  // ticks twice: first abandoned
  EXPECT_FALSE(decoder.push(b[1]).rejection);
  EXPECT_TRUE(decoder.push(b[2]).sample);
  EXPECT_EQ(decoder.statistics().rejected_by(dsp::Rejection::kIncompleteSample), 3U);
}

TEST(DspDecoder, CountsFrameLevelRejectionsByReasonAndNeverUsesThem) {
  DspDecoder decoder;
  auto frames = dsp::encode_sample(sample_at(1, {5, 5, 5, 5}, 1000));
  auto corrupt = frames[0];
  corrupt.data[0] ^= 0x01;
  auto short_frame = frames[1];
  short_frame.length = 6;
  EXPECT_EQ(decoder.push(corrupt).rejection, dsp::Rejection::kBadChecksum);
  EXPECT_EQ(decoder.push(short_frame).rejection, dsp::Rejection::kWrongLength);
  EXPECT_EQ(decoder.statistics().rejected_by(dsp::Rejection::kBadChecksum), 1U);
  EXPECT_EQ(decoder.statistics().rejected_by(dsp::Rejection::kWrongLength), 1U);
  EXPECT_EQ(decoder.statistics().samples, 0U);
}

TEST(DspDecoder, LeavesForeignFramesAlone) {
  DspDecoder decoder;
  CanFrame other;
  other.id = 0x123;
  other.length = 3;
  const auto result = decoder.push(other);
  EXPECT_FALSE(result.sample);
  EXPECT_FALSE(result.rejection);
  EXPECT_EQ(decoder.statistics().foreign_frames, 1U);
}

TEST(DspDecoder, RestartFlagTakesANewBaselineWithoutAJump) {
  DspDecoder decoder;
  auto restarted = sample_at(0, {3000, 3000, 3000, 3000}, 500);
  restarted.status = dsp::kRestarted;
  const auto out = feed(decoder, {sample_at(10, {100, 100, 100, 100}, 90000), restarted,
                                  sample_at(1, {3010, 3010, 3010, 3010}, 10500)});
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(out[1].ticks[0], 0);
  EXPECT_EQ(out[2].ticks[0], 10);
  EXPECT_EQ(decoder.statistics().restarts, 1U);
}

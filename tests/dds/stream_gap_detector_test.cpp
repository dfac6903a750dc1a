#include "drivers/dds/stream_gap_detector.hpp"

#include <gtest/gtest.h>

namespace ravon::drivers::dds {
namespace {

constexpr std::int64_t kMs = 1'000'000;

class StreamGapDetectorTest : public ::testing::Test {
 protected:
  // Samples every 10 ms from writer 1, received 2 ms after their stamp.
  std::optional<StreamGap> feed(std::int64_t stamp_ms, std::uint64_t writer = 1) {
    return detector.on_sample(hal::SystemTime{stamp_ms * kMs}, hal::HostTime{(stamp_ms + 2) * kMs}, writer);
  }
  StreamGapDetector detector{StreamGapConfig{250 * kMs, 100 * kMs}};
};

TEST_F(StreamGapDetectorTest, ASteadyStreamHasNoGap) {
  for (std::int64_t t = 0; t <= 1000; t += 10) EXPECT_FALSE(feed(t)) << t;
  EXPECT_FALSE(detector.on_idle(hal::HostTime{1100 * kMs}));
}

TEST_F(StreamGapDetectorTest, SilenceIsReportedOnceWhenItStartsAndClosedByTheNextSample) {
  feed(0);
  feed(10);
  EXPECT_FALSE(detector.on_idle(hal::HostTime{200 * kMs}));
  const auto open = detector.on_idle(hal::HostTime{300 * kMs});
  ASSERT_TRUE(open);
  EXPECT_EQ(open->cause, GapCause::kSilence);
  EXPECT_TRUE(open->open);
  EXPECT_EQ(open->last_before.ns, 10 * kMs);
  EXPECT_FALSE(open->first_after);
  EXPECT_TRUE(detector.silent());
  EXPECT_FALSE(detector.on_idle(hal::HostTime{400 * kMs}));

  const auto closed = feed(500);
  ASSERT_TRUE(closed);
  EXPECT_EQ(closed->cause, GapCause::kSilence);
  EXPECT_FALSE(closed->open);
  EXPECT_EQ(closed->last_before.ns, 10 * kMs);
  EXPECT_EQ(closed->first_after->ns, 500 * kMs);
  EXPECT_FALSE(feed(510));
}

TEST_F(StreamGapDetectorTest, NoSilenceBeforeTheFirstSample) {
  EXPECT_FALSE(detector.on_idle(hal::HostTime{10'000 * kMs}));
  EXPECT_FALSE(feed(0));
}

TEST_F(StreamGapDetectorTest, ANewWriterIsAGapEvenWithoutSilence) {
  feed(0);
  const auto gap = feed(10, 2);
  ASSERT_TRUE(gap);
  EXPECT_EQ(gap->cause, GapCause::kWriterChanged);
  EXPECT_FALSE(feed(20, 2));
}

TEST_F(StreamGapDetectorTest, LostSamplesAndStampJumpsAndStampsGoingBack) {
  feed(0);
  detector.on_samples_lost(3);
  const auto lost = feed(40);
  ASSERT_TRUE(lost);
  EXPECT_EQ(lost->cause, GapCause::kSamplesLost);
  EXPECT_EQ(lost->lost_samples, 3u);

  const auto jump = feed(200);
  ASSERT_TRUE(jump);
  EXPECT_EQ(jump->cause, GapCause::kStampJump);
  EXPECT_EQ(jump->last_before.ns, 40 * kMs);

  const auto back = feed(150);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->cause, GapCause::kStampBackwards);
}

TEST(StreamGapConfig, RefusesLimitsThatAreNotPositive) {
  EXPECT_TRUE(validate(StreamGapConfig{}));
  const auto silence = validate(StreamGapConfig{0, 1});
  ASSERT_FALSE(silence);
  EXPECT_NE(silence.error().message.find("silence_limit_ns"), std::string::npos);
  EXPECT_FALSE(validate(StreamGapConfig{1, -5}));
}

}  // namespace
}  // namespace ravon::drivers::dds

#include "timesync/frame_pairer.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "time_units.hpp"
#include "timesync/se2.hpp"

namespace ravon::timesync {
namespace {

using testing::kMs;

hal::OdometrySample odometry_at(std::int64_t t_ns, hal::Pose2 pose, double variance) {
  hal::OdometrySample s;
  s.stamps.system = hal::SystemTime{t_ns};
  s.pose = pose;
  s.covariance = {variance, 0, 0, 0, variance, 0, 0, 0, variance};
  return s;
}

class FramePairerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto created = OdometryHistory::create({256, 50 * kMs});
    ASSERT_TRUE(created);
    history = std::move(*created);
  }
  // Straight driving at 1 m/s with a slow turn, one sample every 10 ms up to `until_ms`.
  void drive_until(std::int64_t until_ms) {
    for (; next_ms <= until_ms; next_ms += 10) {
      const double t = static_cast<double>(next_ms) * 1e-3;
      ASSERT_TRUE(history->push(odometry_at(next_ms * kMs, {t, 0.1 * t * t, 0.2 * t}, 1e-4 * (1.0 + t))));
    }
  }
  FramePairerConfig config{30 * kMs, kMs};
  std::unique_ptr<OdometryHistory> history;
  std::int64_t next_ms = 0;
};

TEST_F(FramePairerTest, GivesThePosesAtBothFrameTimesAndTheirDelta) {
  drive_until(200);
  FramePairer pairer(*history, config);
  const PairingResult first = pairer.poll(hal::SystemTime{33 * kMs}, hal::SystemTime{200 * kMs});
  ASSERT_EQ(first.status, PairingStatus::kPaired);
  EXPECT_TRUE(first.has(PairingFlag::kFirstFrame));
  EXPECT_DOUBLE_EQ(first.delta.delta.x, 0.0);

  const PairingResult second = pairer.poll(hal::SystemTime{66 * kMs}, hal::SystemTime{200 * kMs});
  ASSERT_EQ(second.status, PairingStatus::kPaired);
  EXPECT_EQ(second.flags, 0u);
  const Lookup at_previous = history->lookup(hal::SystemTime{33 * kMs});
  const Lookup at_current = history->lookup(hal::SystemTime{66 * kMs});
  const hal::Pose2 expected = between(at_previous.sample.pose, at_current.sample.pose);
  EXPECT_DOUBLE_EQ(second.delta.delta.x, expected.x);
  EXPECT_DOUBLE_EQ(second.delta.delta.y, expected.y);
  EXPECT_DOUBLE_EQ(second.delta.delta.yaw, expected.yaw);
  EXPECT_EQ(second.delta.previous_time.ns, 33 * kMs);
  EXPECT_EQ(second.delta.odometry_age_ns, 4 * kMs);
  EXPECT_GT(second.delta.delta_covariance[0], 0.0);
  EXPECT_EQ(pairer.statistics().paired.load(), 2u);
}

TEST_F(FramePairerTest, WaitsForLateOdometryWithinTheDeadline) {
  drive_until(100);
  FramePairer pairer(*history, config);
  const hal::SystemTime frame{115 * kMs};
  const PairingResult pending = pairer.poll(frame, hal::SystemTime{116 * kMs});
  EXPECT_EQ(pending.status, PairingStatus::kPending);
  drive_until(120);
  const PairingResult late = pairer.poll(frame, hal::SystemTime{125 * kMs});
  ASSERT_EQ(late.status, PairingStatus::kPaired);
  EXPECT_TRUE(late.has(PairingFlag::kLate));
  EXPECT_EQ(pairer.statistics().late.load(), 1u);
  EXPECT_EQ(pairer.statistics().frames.load(), 1u);
}

TEST_F(FramePairerTest, GivesUpOnMissingOdometryAtTheDeadline) {
  drive_until(100);
  FramePairer pairer(*history, config);
  const hal::SystemTime frame{150 * kMs};
  EXPECT_EQ(pairer.poll(frame, hal::SystemTime{170 * kMs}).status, PairingStatus::kPending);
  const PairingResult given_up = pairer.poll(frame, hal::SystemTime{180 * kMs});
  EXPECT_EQ(given_up.status, PairingStatus::kVisionOnly);
  EXPECT_TRUE(given_up.has(PairingFlag::kMissing));
  EXPECT_FALSE(given_up.has(PairingFlag::kLate));
  EXPECT_EQ(pairer.statistics().missing.load(), 1u);

  // The odometry turns up later: the next frame gets its delta from the frame that went vision-only.
  drive_until(250);
  const PairingResult next = pairer.poll(hal::SystemTime{183 * kMs}, hal::SystemTime{250 * kMs});
  ASSERT_EQ(next.status, PairingStatus::kPaired);
  EXPECT_FALSE(next.has(PairingFlag::kFirstFrame));
  EXPECT_EQ(next.delta.previous_time.ns, 150 * kMs);
}

TEST_F(FramePairerTest, FlagsAGapInTheOdometry) {
  drive_until(100);
  next_ms = 300;
  drive_until(400);
  FramePairer pairer(*history, config);
  const PairingResult gap = pairer.poll(hal::SystemTime{200 * kMs}, hal::SystemTime{400 * kMs});
  EXPECT_EQ(gap.status, PairingStatus::kVisionOnly);
  EXPECT_TRUE(gap.has(PairingFlag::kGap));
  EXPECT_EQ(pairer.statistics().gap.load(), 1u);
}

TEST_F(FramePairerTest, FlagsEvictedOdometry) {
  auto small = OdometryHistory::create({8, 50 * kMs});
  ASSERT_TRUE(small);
  for (int i = 0; i < 50; ++i) ASSERT_TRUE((*small)->push(odometry_at(i * 10 * kMs, {}, 0)));
  FramePairer pairer(**small, config);
  const PairingResult old = pairer.poll(hal::SystemTime{100 * kMs}, hal::SystemTime{500 * kMs});
  EXPECT_EQ(old.status, PairingStatus::kVisionOnly);
  EXPECT_TRUE(old.has(PairingFlag::kTooOld));
  EXPECT_EQ(pairer.statistics().too_old.load(), 1u);
}

TEST_F(FramePairerTest, ReturnsFromWaitAfterTheBoundedTimeWhenNothingArrives) {
  FramePairer pairer(*history, config);
  const PairingResult result = pairer.wait(system_now());
  EXPECT_EQ(result.status, PairingStatus::kVisionOnly);
  EXPECT_TRUE(result.has(PairingFlag::kMissing));
}

}  // namespace
}  // namespace ravon::timesync

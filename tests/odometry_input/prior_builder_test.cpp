// The prior builder on a scripted history: the delta between two frame times, and every reason for none.
#include "odometry_input/prior_builder.hpp"

#include <gtest/gtest.h>

#include "scripted_odometry.hpp"

namespace ravon::odometry_input {
namespace {

using testing::at_period;
using testing::kPeriodNs;
using testing::kSpeed;
using testing::line_sample;

std::unique_ptr<timesync::OdometryHistory> history_of(std::int64_t first, std::int64_t last,
                                                      std::size_t capacity = 2048) {
  auto history = timesync::OdometryHistory::create({.capacity = capacity, .max_gap_ns = 100'000'000});
  EXPECT_TRUE(history);
  for (std::int64_t k = first; k <= last; ++k) EXPECT_TRUE((*history)->push(line_sample(k)));
  return std::move(*history);
}

// A camera looking forward: x right, y down, z forward in the vehicle's x forward, y left, z up.
Eigen::Isometry3d forward_camera() {
  Eigen::Matrix3d r;
  r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = Eigen::Vector3d(0.5, 0, 1.5);
  return t;
}

TEST(PriorBuilder, GivesTheDeltaBetweenTwoFramesAndItsCameraPrior) {
  const auto history = history_of(0, 300);
  const PriorBuilder builder(history.get(), forward_camera());
  // Frames between samples: the history interpolates.
  const FramePrior p = builder.build(at_period(100.5), at_period(110.5));
  ASSERT_EQ(p.reason, NoPrior::kNone) << to_string(p.reason);
  ASSERT_TRUE(p.delta && p.prior);
  EXPECT_FALSE(p.vision_only());
  EXPECT_NEAR(p.delta->forward_m, kSpeed * 0.1, 1e-9);
  EXPECT_NEAR(p.delta->left_m, 0, 1e-12);
  EXPECT_NEAR(p.delta->yaw_rad, 0, 1e-12);
  EXPECT_NEAR(p.delta->interval_s, 0.1, 1e-9);
  EXPECT_NEAR(p.delta->age_s, 0.005, 1e-6);
  EXPECT_GT(p.delta->covariance(0, 0), 0);
  // The camera moves forward along its z: points come 0.2 m closer.
  EXPECT_NEAR(p.prior->camera_delta.translation().z(), -kSpeed * 0.1, 1e-6);
  EXPECT_NEAR(p.prior->camera_delta.translation().x(), 0, 1e-6);
}

TEST(PriorBuilder, SaysWhyThereIsNoPrior) {
  const PriorBuilder none(static_cast<const timesync::OdometryHistory*>(nullptr), forward_camera());
  EXPECT_EQ(none.build(at_period(0), at_period(10)).reason, NoPrior::kNoOdometry);

  const auto history = history_of(0, 100);
  const PriorBuilder builder(history.get(), forward_camera());
  EXPECT_EQ(builder.build(std::nullopt, at_period(50)).reason, NoPrior::kFirstFrame);
  // 50 ms past the newest sample: the odometry is late, not silent.
  const FramePrior late = builder.build(at_period(95), at_period(105));
  EXPECT_EQ(late.reason, NoPrior::kNotYet);
  EXPECT_EQ(late.behind_ns, 5 * kPeriodNs);
  EXPECT_TRUE(late.vision_only());

  const auto empty = history_of(1, 0);
  EXPECT_EQ(PriorBuilder(empty.get(), forward_camera()).build(at_period(0), at_period(10)).reason,
            NoPrior::kNotYet);
}

TEST(PriorBuilder, OdometrySilentForTwoSecondsSendsFramesVisionOnlyFlagged) {
  const auto history = history_of(0, 100);  // the odometry stops at 1 s
  PriorConfig config;
  config.silent_after_ns = 2'000'000'000;
  const PriorBuilder builder(history.get(), forward_camera(), config);
  // Frames at 10 Hz go on for 4 s: not yet while the odometry is less than 2 s behind, then silent.
  int not_yet = 0;
  int silent = 0;
  for (int frame = 11; frame <= 50; ++frame) {
    const FramePrior p = builder.build(at_period(10.0 * (frame - 1)), at_period(10.0 * frame));
    ASSERT_TRUE(p.vision_only()) << frame;
    EXPECT_FALSE(p.prior) << frame;
    const std::int64_t behind = (10 * frame - 100) * kPeriodNs;
    EXPECT_EQ(p.behind_ns, behind) << frame;
    EXPECT_EQ(p.reason, behind > config.silent_after_ns ? NoPrior::kSilent : NoPrior::kNotYet) << frame;
    (p.reason == NoPrior::kSilent ? silent : not_yet)++;
  }
  EXPECT_EQ(not_yet, 20);
  EXPECT_EQ(silent, 20);
  EXPECT_STREQ(to_string(NoPrior::kSilent), "odometry silent");
}

TEST(PriorBuilder, NeverBuildsAcrossAHistoryGapOrFromEvictedSamples) {
  auto history = history_of(0, 100);
  for (std::int64_t k = 150; k <= 200; ++k) ASSERT_TRUE(history->push(line_sample(k)));  // 0.5 s hole
  const PriorBuilder builder(history.get(), forward_camera());
  EXPECT_EQ(builder.build(at_period(95), at_period(120)).reason, NoPrior::kGap);
  EXPECT_EQ(builder.build(at_period(120), at_period(160)).reason, NoPrior::kGap);
  EXPECT_EQ(builder.build(at_period(160), at_period(170)).reason, NoPrior::kNone);

  const auto small = history_of(0, 300, 64);
  const PriorBuilder recent(small.get(), forward_camera());
  EXPECT_EQ(recent.build(at_period(10), at_period(290)).reason, NoPrior::kTooOld);
  EXPECT_EQ(recent.build(at_period(280), at_period(290)).reason, NoPrior::kNone);
}

TEST(PriorBuilder, TakesTheRigsOdometryUncertainty) {
  const auto history = history_of(0, 300);
  PriorConfig loose;
  loose.uncertainty.tilt_sigma_rad_per_m = 0.3;
  const FramePrior tight =
      PriorBuilder(history.get(), forward_camera()).build(at_period(100), at_period(110));
  const FramePrior wide =
      PriorBuilder(history.get(), forward_camera(), loose).build(at_period(100), at_period(110));
  ASSERT_TRUE(tight.prior && wide.prior);
  EXPECT_GT(wide.prior->covariance.trace(), tight.prior->covariance.trace());
}

}  // namespace
}  // namespace ravon::odometry_input

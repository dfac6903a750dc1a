#include "timesync/odometry_history.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "time_units.hpp"
#include "timesync/se2.hpp"

namespace ravon::timesync {
namespace {

using testing::kMs;

std::unique_ptr<OdometryHistory> make_history(std::size_t capacity = 16, std::int64_t max_gap_ns = 50 * kMs) {
  auto history = OdometryHistory::create({capacity, max_gap_ns});
  EXPECT_TRUE(history) << history.error().message;
  return std::move(*history);
}

hal::OdometrySample sample_at(std::int64_t t_ns, hal::Pose2 pose, double variance) {
  hal::OdometrySample s;
  s.stamps.system = hal::SystemTime{t_ns};
  s.stamps.device = hal::DeviceTime{static_cast<std::uint64_t>(t_ns / 1000), 1'000'000, 32};
  s.pose = pose;
  s.covariance = {variance, 0, 0, 0, variance, 0, 0, 0, variance / 10};
  return s;
}

TEST(OdometryHistory, AnswersAtASampleWithThatSample) {
  auto history = make_history();
  ASSERT_TRUE(history->push(sample_at(100 * kMs, {1, 2, 0.1}, 0.01)));
  ASSERT_TRUE(history->push(sample_at(110 * kMs, {1.1, 2, 0.1}, 0.02)));
  const Lookup at_first = history->lookup(hal::SystemTime{100 * kMs});
  ASSERT_EQ(at_first.status, LookupStatus::kPose);
  EXPECT_DOUBLE_EQ(at_first.sample.pose.x, 1.0);
  EXPECT_EQ(at_first.nearest_sample_ns, 0);
  const Lookup at_newest = history->lookup(hal::SystemTime{110 * kMs});
  ASSERT_EQ(at_newest.status, LookupStatus::kPose);
  EXPECT_DOUBLE_EQ(at_newest.sample.pose.x, 1.1);
  EXPECT_DOUBLE_EQ(at_newest.sample.covariance[0], 0.02);
}

TEST(OdometryHistory, InterpolatesPoseAndCovarianceBetweenSamples) {
  auto history = make_history();
  const hal::Pose2 a{0, 0, 0};
  const hal::Pose2 b{2, 2, M_PI / 2};
  ASSERT_TRUE(history->push(sample_at(0, a, 0.01)));
  ASSERT_TRUE(history->push(sample_at(40 * kMs, b, 0.03)));
  const Lookup mid = history->lookup(hal::SystemTime{10 * kMs});
  ASSERT_EQ(mid.status, LookupStatus::kPose);
  const hal::Pose2 expected = interpolate(a, b, 0.25);
  EXPECT_NEAR(mid.sample.pose.x, expected.x, 1e-12);
  EXPECT_NEAR(mid.sample.pose.y, expected.y, 1e-12);
  EXPECT_NEAR(mid.sample.pose.yaw, M_PI / 8, 1e-12);
  EXPECT_NEAR(mid.sample.covariance[0], 0.015, 1e-12);
  EXPECT_EQ(mid.sample.stamps.system->ns, 10 * kMs);
  EXPECT_EQ(mid.nearest_sample_ns, 10 * kMs);
}

TEST(OdometryHistory, SaysNotYetForTimesAfterTheNewestSample) {
  auto history = make_history();
  EXPECT_EQ(history->lookup(hal::SystemTime{5}).status, LookupStatus::kNotYet);
  ASSERT_TRUE(history->push(sample_at(10 * kMs, {}, 0)));
  const Lookup later = history->lookup(hal::SystemTime{10 * kMs + 1});
  EXPECT_EQ(later.status, LookupStatus::kNotYet);
  ASSERT_TRUE(later.newest);
  EXPECT_EQ(later.newest->ns, 10 * kMs);
}

TEST(OdometryHistory, SaysTooOldForEvictedTimes) {
  auto history = make_history(4);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(history->push(sample_at(i * 10 * kMs, {i * 0.1, 0, 0}, 0)));
  EXPECT_EQ(history->lookup(hal::SystemTime{15 * kMs}).status, LookupStatus::kTooOld);
  EXPECT_EQ(history->lookup(hal::SystemTime{85 * kMs}).status, LookupStatus::kPose);
}

TEST(OdometryHistory, SaysGapWhenTheSamplesAroundAreTooFarApart) {
  auto history = make_history(16, 50 * kMs);
  ASSERT_TRUE(history->push(sample_at(0, {}, 0)));
  ASSERT_TRUE(history->push(sample_at(200 * kMs, {1, 0, 0}, 0)));
  ASSERT_TRUE(history->push(sample_at(210 * kMs, {1.1, 0, 0}, 0)));
  EXPECT_EQ(history->lookup(hal::SystemTime{100 * kMs}).status, LookupStatus::kGap);
  EXPECT_EQ(history->lookup(hal::SystemTime{205 * kMs}).status, LookupStatus::kPose);
}

TEST(OdometryHistory, RefusesSamplesOutOfOrderOrNotFinite) {
  auto history = make_history();
  ASSERT_TRUE(history->push(sample_at(10 * kMs, {}, 0)));
  auto same = history->push(sample_at(10 * kMs, {}, 0));
  ASSERT_FALSE(same);
  EXPECT_EQ(same.error().code, hal::ErrorCode::kInvalidData);
  auto nan = history->push(sample_at(20 * kMs, {std::nan(""), 0, 0}, 0));
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().message.find("not finite"), std::string::npos);
  EXPECT_EQ(history->pushed(), 1u);
}

TEST(OdometryHistory, RefusesABadConfig) {
  auto history = OdometryHistory::create({1, 10});
  ASSERT_FALSE(history);
  EXPECT_NE(history.error().message.find("capacity"), std::string::npos);
}

}  // namespace
}  // namespace ravon::timesync

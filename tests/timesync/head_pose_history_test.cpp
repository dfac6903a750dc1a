#include "timesync/head_pose_history.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "time_units.hpp"
#include "timesync/head_kinematics.hpp"

namespace ravon::timesync {
namespace {

using ::testing::HasSubstr;
using testing::kMs;

std::unique_ptr<HeadPoseHistory> make_head_history(std::size_t capacity = 16,
                                                   std::int64_t max_gap_ns = 50 * kMs) {
  auto history = HeadPoseHistory::create({capacity, max_gap_ns});
  EXPECT_TRUE(history) << history.error().message;
  return std::move(*history);
}

hal::HeadJointSample joints_at(std::int64_t t_ns, double pan_rad, double tilt_rad,
                               std::uint32_t sequence = 0) {
  hal::HeadJointSample s;
  s.stamps.system = hal::SystemTime{t_ns};
  s.stamps.device = hal::DeviceTime{static_cast<std::uint64_t>(t_ns / 1000), 1'000'000, 32};
  s.sequence = sequence;
  s.pan_rad = pan_rad;
  s.tilt_rad = tilt_rad;
  return s;
}

TEST(HeadPoseHistory, AnswersAtASampleWithThatSample) {
  auto history = make_head_history();
  ASSERT_TRUE(history->push(joints_at(100 * kMs, 0.1, -0.05, 7)));
  ASSERT_TRUE(history->push(joints_at(110 * kMs, 0.2, -0.04, 8)));
  const HeadLookup at_first = history->lookup(hal::SystemTime{100 * kMs});
  ASSERT_EQ(at_first.status, LookupStatus::kPose);
  EXPECT_EQ(at_first.sample.pan_rad, 0.1);
  EXPECT_EQ(at_first.sample.tilt_rad, -0.05);
  EXPECT_EQ(at_first.sample.sequence, 7u);
  EXPECT_EQ(at_first.nearest_sample_ns, 0);
  const HeadLookup at_newest = history->lookup(hal::SystemTime{110 * kMs});
  ASSERT_EQ(at_newest.status, LookupStatus::kPose);
  EXPECT_EQ(at_newest.sample.pan_rad, 0.2);
  EXPECT_EQ(at_newest.sample.sequence, 8u);
}

TEST(HeadPoseHistory, InterpolatesTheAnglesLinearlyBetweenSamples) {
  auto history = make_head_history();
  ASSERT_TRUE(history->push(joints_at(0, 0.0, 0.2, 1)));
  ASSERT_TRUE(history->push(joints_at(40 * kMs, 0.4, -0.2, 2)));
  const HeadLookup quarter = history->lookup(hal::SystemTime{10 * kMs});
  ASSERT_EQ(quarter.status, LookupStatus::kPose);
  EXPECT_NEAR(quarter.sample.pan_rad, 0.1, 1e-12);
  EXPECT_NEAR(quarter.sample.tilt_rad, 0.1, 1e-12);
  EXPECT_EQ(quarter.sample.stamps.system->ns, 10 * kMs);
  EXPECT_EQ(quarter.sample.sequence, 1u);  // the nearer sample's
  EXPECT_EQ(quarter.nearest_sample_ns, 10 * kMs);
  const HeadLookup late = history->lookup(hal::SystemTime{35 * kMs});
  ASSERT_EQ(late.status, LookupStatus::kPose);
  EXPECT_NEAR(late.sample.pan_rad, 0.35, 1e-12);
  EXPECT_EQ(late.sample.sequence, 2u);
  EXPECT_EQ(late.nearest_sample_ns, 5 * kMs);
}

TEST(HeadPoseHistory, SaysNotYetForTimesAfterTheNewestSample) {
  auto history = make_head_history();
  EXPECT_EQ(history->lookup(hal::SystemTime{5}).status, LookupStatus::kNotYet);
  ASSERT_TRUE(history->push(joints_at(10 * kMs, 0, 0)));
  const HeadLookup later = history->lookup(hal::SystemTime{10 * kMs + 1});
  EXPECT_EQ(later.status, LookupStatus::kNotYet);
  ASSERT_TRUE(later.newest);
  EXPECT_EQ(later.newest->ns, 10 * kMs);
}

TEST(HeadPoseHistory, SaysTooOldForTimesWhoseSamplesWereEvicted) {
  auto history = make_head_history(4);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(history->push(joints_at(i * 10 * kMs, i * 0.01, 0)));
  EXPECT_EQ(history->lookup(hal::SystemTime{15 * kMs}).status, LookupStatus::kTooOld);
  EXPECT_EQ(history->lookup(hal::SystemTime{85 * kMs}).status, LookupStatus::kPose);
}

TEST(HeadPoseHistory, SaysGapWhenTheSamplesAroundAreTooFarApart) {
  auto history = make_head_history(16, 50 * kMs);
  ASSERT_TRUE(history->push(joints_at(0, 0, 0)));
  ASSERT_TRUE(history->push(joints_at(200 * kMs, 0.3, 0)));
  ASSERT_TRUE(history->push(joints_at(210 * kMs, 0.31, 0)));
  EXPECT_EQ(history->lookup(hal::SystemTime{100 * kMs}).status, LookupStatus::kGap);
  EXPECT_EQ(history->lookup(hal::SystemTime{205 * kMs}).status, LookupStatus::kPose);
}

TEST(HeadPoseHistory, RefusesASampleWithoutASystemTime) {
  auto history = make_head_history();
  hal::HeadJointSample unmapped = joints_at(10 * kMs, 0, 0, 42);
  unmapped.stamps.system.reset();
  const auto pushed = history->push(unmapped);
  ASSERT_FALSE(pushed);
  EXPECT_EQ(pushed.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_THAT(pushed.error().message, HasSubstr("head pose history: sample 42 has no system time"));
  EXPECT_EQ(history->pushed(), 0u);
}

TEST(HeadPoseHistory, RefusesASampleThatIsNotNewerThanTheLastOne) {
  auto history = make_head_history();
  ASSERT_TRUE(history->push(joints_at(10 * kMs, 0, 0)));
  const auto same = history->push(joints_at(10 * kMs, 0, 0));
  ASSERT_FALSE(same);
  EXPECT_THAT(same.error().message, HasSubstr("is not newer than the last one"));
  EXPECT_FALSE(history->push(joints_at(5 * kMs, 0, 0)));
  EXPECT_EQ(history->pushed(), 1u);
}

TEST(HeadPoseHistory, RefusesAnAngleThatIsNotFinite) {
  auto history = make_head_history();
  const auto pan = history->push(joints_at(10 * kMs, std::nan(""), 0));
  ASSERT_FALSE(pan);
  EXPECT_EQ(pan.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_THAT(pan.error().message, HasSubstr("not finite"));
  EXPECT_FALSE(history->push(joints_at(20 * kMs, 0, std::numeric_limits<double>::infinity())));
  EXPECT_EQ(history->pushed(), 0u);
}

TEST(HeadPoseHistory, RefusesABadConfig) {
  auto small = HeadPoseHistory::create({1, 10});
  ASSERT_FALSE(small);
  EXPECT_THAT(small.error().message, HasSubstr("head pose history: capacity"));
  auto no_gap = HeadPoseHistory::create({16, 0});
  ASSERT_FALSE(no_gap);
  EXPECT_THAT(no_gap.error().message, HasSubstr("max_gap_ns"));
}

TEST(HeadPoseHistory, LastBeforeGivesTheNewestStoredSampleAtOrBeforeTWithoutInterpolating) {
  auto history = make_head_history(4);
  EXPECT_FALSE(history->last_before(hal::SystemTime{0}));
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(history->push(joints_at(i * 10 * kMs, i * 0.1, 0, i)));
  const auto between = history->last_before(hal::SystemTime{39 * kMs});
  ASSERT_TRUE(between);
  EXPECT_EQ(between->sequence, 3u);
  EXPECT_DOUBLE_EQ(between->pan_rad, 0.3);  // not 0.39, the angle at 39 ms
  EXPECT_EQ(between->stamps.system->ns, 30 * kMs);
  EXPECT_EQ(history->last_before(hal::SystemTime{40 * kMs})->sequence, 4u);
  EXPECT_EQ(history->last_before(hal::SystemTime{90 * kMs})->sequence, 5u);  // past the newest: the newest
  EXPECT_FALSE(history->last_before(hal::SystemTime{15 * kMs}));             // evicted
}

TEST(HeadPoseHistory, LastBeforeIgnoresGaps) {
  auto history = make_head_history(16, 50 * kMs);
  ASSERT_TRUE(history->push(joints_at(0, 0.1, 0, 1)));
  ASSERT_TRUE(history->push(joints_at(200 * kMs, 0.3, 0, 2)));
  const auto across = history->last_before(hal::SystemTime{100 * kMs});
  ASSERT_TRUE(across);
  EXPECT_EQ(across->sequence, 1u);
}

TEST(HeadPoseHistory, GivesTheCameraPoseOnlyForAnAnsweredLookup) {
  auto history = make_head_history();
  ASSERT_TRUE(history->push(joints_at(0, 0.0, 0.0)));
  ASSERT_TRUE(history->push(joints_at(20 * kMs, 0.2, 0.1)));
  hal::PanTiltChain chain;
  chain.tilt_from_camera.translation = {0.1, 0, 0};
  const auto pose = vehicle_from_camera(chain, history->lookup(hal::SystemTime{10 * kMs}));
  ASSERT_TRUE(pose);
  EXPECT_TRUE(pose->isApprox(vehicle_from_camera(chain, 0.1, 0.05), 1e-12));
  EXPECT_FALSE(vehicle_from_camera(chain, history->lookup(hal::SystemTime{30 * kMs})));
}

}  // namespace
}  // namespace ravon::timesync

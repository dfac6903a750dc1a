// The pan/tilt unit's side of the odometry input: the simulated unit through its CAN frames and the clock
// mapper into the head pose history (HeadFeed), each frame's extrinsics from it (HeadExtrinsics) with every
// non-answer, and the prior through the extrinsics of both frames.
#include "odometry_input/head_feed.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <limits>

#include "mocks/sim/head.hpp"
#include "odometry_input/head_extrinsics.hpp"
#include "odometry_input/head_source.hpp"
#include "odometry_input/prior_builder.hpp"
#include "scripted_odometry.hpp"
#include "timesync/head_kinematics.hpp"

namespace ravon::odometry_input {
namespace {

using namespace std::chrono_literals;
using mocks::sim::kRadPerDeg;

constexpr std::int64_t kHostEpochNs = 1'700'000'000'000'000'000;
constexpr std::int64_t kUnitPeriodNs = 10'000'000;
constexpr std::int64_t kStartNs = 1'000'000'000'000;

mocks::sim::HeadConfig swinging_head() {
  mocks::sim::HeadConfig config;
  config.profile = mocks::sim::HeadProfile::kSinusoid;
  config.pan_amplitude_rad = 30 * kRadPerDeg;
  config.pan_frequency_hz = 0.2;
  config.tilt_amplitude_rad = 10 * kRadPerDeg;
  config.tilt_frequency_hz = 0.1;
  return config;
}

TEST(HeadFeed, FillsTheHistoryFromTheSimulatedUnitAndEnds) {
  const mocks::sim::HeadConfig config = swinging_head();
  const mocks::sim::HeadSimulator unit(3, config, 10'000'000'000, kHostEpochNs);
  const auto& samples = unit.samples();
  ASSERT_GT(samples.size(), 900u);
  timesync::ClockMapperConfig clock;
  clock.transport_latency_ns = config.latency_ns;
  auto source = sim_ptu_source(samples, clock);
  ASSERT_TRUE(source) << source.error().message;
  const HeadFeedConfig feed_config = head_feed_config_of(samples.size());
  EXPECT_GT(feed_config.history.capacity, samples.size()) << "a finite drive is kept whole";
  auto feed = HeadFeed::start(std::move(*source), feed_config);
  ASSERT_TRUE(feed) << feed.error().message;
  EXPECT_FALSE((*feed)->wait_for(hal::SystemTime{std::numeric_limits<std::int64_t>::max()}, 30s))
      << "no sample that late; the wait ends with the source";
  const HeadFeedStatistics stats = (*feed)->statistics();
  ASSERT_TRUE(stats.finished);
  EXPECT_EQ(stats.source_errors, 0u);
  EXPECT_EQ(stats.samples + stats.rejected, samples.size());
  EXPECT_GT(stats.samples, samples.size() * 99 / 100);
  EXPECT_EQ((*feed)->history().pushed(), stats.samples);

  // The unit's clock is mapped onto the simulator's host clock (host epoch + true time): the history's
  // angles at a time are the true ones then, within the noise, the 0.01 degree steps and the mapping.
  int checked = 0;
  for (std::int64_t t = 1'000'000'000; t < 9'000'000'000; t += 123'456'789) {
    const timesync::HeadLookup lookup = (*feed)->history().lookup(hal::SystemTime{kHostEpochNs + t});
    ASSERT_EQ(lookup.status, timesync::LookupStatus::kPose) << t;
    const mocks::sim::JointAngles truth = unit.at(t);
    EXPECT_NEAR(lookup.sample.pan_rad, truth.pan_rad, 0.1 * kRadPerDeg) << t;
    EXPECT_NEAR(lookup.sample.tilt_rad, truth.tilt_rad, 0.1 * kRadPerDeg) << t;
    ++checked;
  }
  EXPECT_GT(checked, 50);
  (*feed)->stop();
  (*feed)->stop();  // idempotent
}

// A unit panning at 10 degrees a second, tilt at a fifth of the pan, sampled at 100 Hz on system time.
hal::HeadJointSample ramp(std::int64_t k) {
  hal::HeadJointSample s;
  s.stamps.system = hal::SystemTime{kStartNs + k * kUnitPeriodNs};
  s.sequence = static_cast<std::uint32_t>(k);
  s.pan_rad = 0.1 * kRadPerDeg * static_cast<double>(k);
  s.tilt_rad = 0.2 * s.pan_rad;
  return s;
}

hal::SystemTime at(double k) {
  return hal::SystemTime{kStartNs + static_cast<std::int64_t>(k * static_cast<double>(kUnitPeriodNs))};
}

hal::PanTiltChain test_chain() {
  hal::PanTiltChain chain;
  chain.vehicle_from_base.translation = {1.0, 0.0, 1.2};
  chain.pan_from_tilt_joint.translation = {0.05, 0.0, 0.1};
  // The camera looking along the tilt stage's x: x right, y down, z forward.
  chain.tilt_from_camera.rotation = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  chain.tilt_from_camera.translation = {0.02, 0.1, 0.0};
  return chain;
}

std::unique_ptr<timesync::HeadPoseHistory> ramp_history(std::size_t capacity = 2048) {
  auto history = timesync::HeadPoseHistory::create({.capacity = capacity, .max_gap_ns = 50'000'000});
  EXPECT_TRUE(history);
  for (std::int64_t k = 0; k <= 100; ++k) EXPECT_TRUE((*history)->push(ramp(k)));
  // Samples 101..109 lost: a gap of 100 ms, more than max_gap_ns.
  for (std::int64_t k = 110; k <= 200; ++k) EXPECT_TRUE((*history)->push(ramp(k)));
  return std::move(*history);
}

TEST(HeadExtrinsics, InterpolatesTheJointAnglesAtTheMidTimeAndGivesTheChainsPose) {
  const auto history = ramp_history();
  const hal::PanTiltChain chain = test_chain();
  const HeadExtrinsics head(history.get(), chain);
  EXPECT_EQ(head.timing(), HeadTiming::kInterpolate);
  for (const double k : {10.0, 42.25, 57.5, 99.9, 150.75}) {
    const FrameHead frame = head.at(at(k));
    ASSERT_TRUE(frame.known()) << k << ": " << timesync::to_string(frame.status);
    EXPECT_NEAR(frame.pan_rad, 0.1 * kRadPerDeg * k, 1e-9) << k;
    EXPECT_NEAR(frame.tilt_rad, 0.02 * kRadPerDeg * k, 1e-9) << k;
    EXPECT_TRUE(frame.vehicle_from_camera.isApprox(
        timesync::vehicle_from_camera(chain, frame.pan_rad, frame.tilt_rad), 1e-12))
        << k;
  }
}

TEST(HeadExtrinsics, SaysWhyThereIsNoHeadPose) {
  const auto history = ramp_history(150);  // the oldest samples are evicted
  const HeadExtrinsics head(history.get(), test_chain());
  EXPECT_EQ(head.at(at(200.5)).status, timesync::LookupStatus::kNotYet);
  EXPECT_EQ(head.at(at(105)).status, timesync::LookupStatus::kGap);
  EXPECT_EQ(head.at(at(20)).status, timesync::LookupStatus::kTooOld);
  EXPECT_TRUE(head.at(at(60)).known());

  auto empty = timesync::HeadPoseHistory::create({});
  ASSERT_TRUE(empty);
  const HeadExtrinsics none(empty->get(), test_chain());
  EXPECT_EQ(none.at(at(0)).status, timesync::LookupStatus::kNotYet);
  // A frame that must still be placed: the unit's newest sample before it, or the chain at zero angles.
  const FrameHead late = head.best_guess(at(200.5));
  EXPECT_EQ(late.status, timesync::LookupStatus::kNotYet);
  EXPECT_NEAR(late.pan_rad, ramp(200).pan_rad, 1e-12);
  const FrameHead across = head.best_guess(at(105));
  EXPECT_EQ(across.status, timesync::LookupStatus::kGap);
  EXPECT_NEAR(across.pan_rad, ramp(100).pan_rad, 1e-12);
  const FrameHead nothing = none.best_guess(at(0));
  EXPECT_EQ(nothing.status, timesync::LookupStatus::kNotYet);
  EXPECT_TRUE(nothing.vehicle_from_camera.isApprox(timesync::vehicle_from_camera(test_chain(), 0, 0)));
}

TEST(HeadExtrinsics, TheNaiveLastSampleBeforeLagsTheHead) {
  const auto history = ramp_history();
  const HeadExtrinsics naive(history.get(), test_chain(), HeadTiming::kLastBefore);
  EXPECT_STREQ(to_string(naive.timing()), "last_before");
  const FrameHead frame = naive.at(at(42.75));
  ASSERT_TRUE(frame.known());
  EXPECT_NEAR(frame.pan_rad, ramp(42).pan_rad, 1e-12) << "the sample before, not the angle at the mid-time";
  // It answers where interpolation would not: across the gap and past the newest sample.
  EXPECT_NEAR(naive.at(at(105)).pan_rad, ramp(100).pan_rad, 1e-12);
  EXPECT_TRUE(naive.at(at(250)).known());
  EXPECT_EQ(naive.at(at(-5)).status, timesync::LookupStatus::kTooOld);
}

TEST(PriorBuilder, OnAMovingHeadTakesTheExtrinsicsOfBothFrames) {
  auto history = timesync::OdometryHistory::create({.capacity = 1024, .max_gap_ns = 100'000'000});
  ASSERT_TRUE(history);
  for (std::int64_t k = 0; k <= 300; ++k) ASSERT_TRUE((*history)->push(testing::line_sample(k)));
  const hal::PanTiltChain chain = test_chain();
  const Eigen::Isometry3d before = timesync::vehicle_from_camera(chain, 10 * kRadPerDeg, 2 * kRadPerDeg);
  const Eigen::Isometry3d now = timesync::vehicle_from_camera(chain, 14 * kRadPerDeg, 1 * kRadPerDeg);
  const PriorConfig config = {};
  const PriorBuilder builder(history->get(), before, config);
  const FramePrior moving = builder.build(testing::at_period(100.5), testing::at_period(110.5), before, now);
  ASSERT_EQ(moving.reason, NoPrior::kNone) << to_string(moving.reason);
  ASSERT_TRUE(moving.delta && moving.prior);
  const vo::MotionPrior expected = vo::camera_prior(*moving.delta, before, now, config.uncertainty);
  EXPECT_TRUE(moving.prior->camera_delta.isApprox(expected.camera_delta, 1e-12));
  EXPECT_TRUE(moving.prior->covariance.isApprox(expected.covariance, 1e-12));
  EXPECT_TRUE(moving.prior->wheel_directions.isApprox(expected.wheel_directions, 1e-12));
  EXPECT_TRUE(moving.prior->vehicle_delta.isApprox(expected.vehicle_delta, 1e-12));
  // The head turned 4 degrees between the frames: the fixed prior misses that rotation.
  const FramePrior fixed = builder.build(testing::at_period(100.5), testing::at_period(110.5));
  ASSERT_TRUE(fixed.prior);
  EXPECT_TRUE(fixed.prior->camera_delta.isApprox(vo::camera_prior(*fixed.delta, before).camera_delta, 1e-12));
  const double turned =
      Eigen::AngleAxisd(moving.prior->camera_delta.linear() * fixed.prior->camera_delta.linear().transpose())
          .angle();
  EXPECT_GT(turned, 3 * kRadPerDeg);
  // Without odometry the moving head changes nothing of the reasons.
  EXPECT_EQ(builder.build(std::nullopt, testing::at_period(10), before, now).reason, NoPrior::kFirstFrame);
  EXPECT_STREQ(to_string(NoPrior::kNoHeadPose), "head pose unknown");
}

}  // namespace
}  // namespace ravon::odometry_input

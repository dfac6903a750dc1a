// The simulated pan/tilt unit: the scripted profiles and commands stay within the unit's range and rate, the
// chain puts the camera where the fixed one is at 0, 0, the world renders from the head's pose, and the
// reports carry the unit's clock, quantisation and noise.
#include "mocks/sim/head.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mocks/sim/world.hpp"
#include "sim_test_config.hpp"
#include "timesync/head_kinematics.hpp"

namespace ravon::mocks::sim {
namespace head_test {

constexpr std::int64_t kHostEpoch = 1'000'000'000'000'000'000;
constexpr std::int64_t kMs = 1'000'000;

double rotation_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd((a.linear().transpose() * b.linear())).angle() / kRadPerDeg;
}

// The largest joint rate over [0, duration), by finite differences at 1 ms.
double fastest_rate(const HeadMotion& motion, std::int64_t duration_ns) {
  double fastest = 0;
  JointAngles previous = motion.at(0);
  for (std::int64_t t = kMs; t < duration_ns; t += kMs) {
    const JointAngles now = motion.at(t);
    fastest = std::max({fastest, std::abs(now.pan_rad - previous.pan_rad) / 1e-3,
                        std::abs(now.tilt_rad - previous.tilt_rad) / 1e-3});
    previous = now;
  }
  return fastest;
}

TEST(SimHead, TheSinusoidSwingsWithinItsAmplitudeAndRate) {
  HeadConfig config;
  config.profile = HeadProfile::kSinusoid;
  config.tilt_amplitude_rad = 10 * kRadPerDeg;
  const HeadMotion motion(3, config);
  EXPECT_NEAR(motion.at(1'250'000'000).pan_rad, config.pan_amplitude_rad, 1e-9);  // a quarter period
  double widest = 0;
  for (std::int64_t t = 0; t < 20'000 * kMs; t += 10 * kMs)
    widest = std::max(widest, std::abs(motion.at(t).pan_rad));
  EXPECT_NEAR(widest, config.pan_amplitude_rad, 1e-3);
  EXPECT_LE(fastest_rate(motion, 10'000 * kMs),
            2 * std::numbers::pi * 0.2 * config.pan_amplitude_rad * 1.001);
}

TEST(SimHead, StepsMoveAtTheUnitsRateToTargetsWithinTheAmplitudeAndHoldThem) {
  HeadConfig config;
  config.profile = HeadProfile::kSteps;
  config.pan_amplitude_rad = 45 * kRadPerDeg;
  config.tilt_amplitude_rad = 15 * kRadPerDeg;
  const HeadMotion motion(5, config);
  const auto period = static_cast<std::int64_t>(config.step_period_s * 1e9);
  int moved = 0;
  for (int step = 1; step < 10; ++step) {
    const JointAngles held = motion.at(step * period - kMs);  // the end of a step: the target reached
    EXPECT_EQ(held.pan_rate_rad_s, 0);
    EXPECT_EQ(held.tilt_rate_rad_s, 0);
    EXPECT_LE(std::abs(held.pan_rad), config.pan_amplitude_rad);
    EXPECT_LE(std::abs(held.tilt_rad), config.tilt_amplitude_rad);
    if (std::abs(held.pan_rad - motion.at((step - 1) * period - kMs).pan_rad) > 5 * kRadPerDeg) ++moved;
  }
  EXPECT_GE(moved, 5);
  EXPECT_LE(fastest_rate(motion, 30 * period / 10), config.max_rate_rad_s * 1.001);
  EXPECT_GT(fastest_rate(motion, 30 * period / 10), config.max_rate_rad_s * 0.99);
}

TEST(SimHead, HeldStaysAtItsAmplitudesTheWholeDrive) {
  HeadConfig config;
  config.profile = HeadProfile::kHeld;
  config.pan_amplitude_rad = -30 * kRadPerDeg;
  config.tilt_amplitude_rad = 5 * kRadPerDeg;
  EXPECT_FALSE(validate(config)) << "amplitudes are magnitudes";
  config.pan_amplitude_rad = 30 * kRadPerDeg;
  ASSERT_TRUE(validate(config));
  const HeadMotion motion(2, config);
  for (std::int64_t t = -1'000 * kMs; t < 20'000 * kMs; t += 250 * kMs) {
    const JointAngles a = motion.at(t);
    EXPECT_EQ(a.pan_rad, config.pan_amplitude_rad);
    EXPECT_EQ(a.tilt_rad, config.tilt_amplitude_rad);
    EXPECT_EQ(a.pan_rate_rad_s, 0);
  }
  EXPECT_EQ(*head_profile_from_name("held"), HeadProfile::kHeld);
}

TEST(SimHead, CommandsMoveTheHeadAtItsRateWithinItsLimits) {
  HeadConfig config;  // fixed until commanded
  HeadMotion motion(1, config);
  const std::int64_t t0 = 2'000 * kMs;
  EXPECT_EQ(motion.command(t0, HeadCommandMode::kPosition, 50 * kRadPerDeg, 0),
            HeadCommandOutcome::kBeyondJointLimits);
  EXPECT_EQ(motion.command(t0, HeadCommandMode::kVelocity, 0, 90 * kRadPerDeg),
            HeadCommandOutcome::kRateTooHigh);
  EXPECT_FALSE(motion.commanded());
  ASSERT_EQ(motion.command(t0, HeadCommandMode::kPosition, 30 * kRadPerDeg, -6 * kRadPerDeg),
            HeadCommandOutcome::kAccepted);
  EXPECT_NEAR(motion.at(t0 + 250 * kMs).pan_rad, 15 * kRadPerDeg, 1e-9);   // 60 deg/s
  EXPECT_NEAR(motion.at(t0 + 250 * kMs).tilt_rad, -6 * kRadPerDeg, 1e-9);  // reached after 100 ms
  EXPECT_NEAR(motion.at(t0 + 600 * kMs).pan_rad, 30 * kRadPerDeg, 1e-9);
  EXPECT_EQ(motion.at(t0 + 600 * kMs).pan_rate_rad_s, 0);

  const std::int64_t t1 = t0 + 1'000 * kMs;
  ASSERT_EQ(motion.command(t1, HeadCommandMode::kVelocity, 20 * kRadPerDeg, 0),
            HeadCommandOutcome::kAccepted);
  EXPECT_NEAR(motion.at(t1 + 500 * kMs).pan_rad, 40 * kRadPerDeg, 1e-9);
  EXPECT_NEAR(motion.at(t1 + 5'000 * kMs).pan_rad, config.pan_limit_rad, 1e-9);  // held at the limit
  const std::int64_t t2 = t1 + 600 * kMs;
  const double at_stop = motion.at(t2).pan_rad;
  ASSERT_EQ(motion.command(t2, HeadCommandMode::kStop, 0, 0), HeadCommandOutcome::kAccepted);
  EXPECT_EQ(motion.at(t2 + 3'000 * kMs).pan_rad, at_stop);
}

TEST(SimHead, ReportsCarryTheUnitsClockQuantisationNoiseAndFlags) {
  HeadConfig config;
  config.profile = HeadProfile::kSinusoid;
  config.stamp_lag_ns = 5 * kMs;
  const HeadSimulator head(9, config, 20'000 * kMs, kHostEpoch);
  const auto& samples = head.samples();
  ASSERT_NEAR(static_cast<double>(samples.size()), 2100, 2);  // from a second before the drive
  const HeadMotion truth(9, config);
  double error_sum = 0, error_square_sum = 0;
  int moving = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const hal::HeadJointSample& s = samples[i];
    EXPECT_EQ(s.stamps.device.counter_bits, 32);
    EXPECT_EQ(s.stamps.device.ticks_per_second, 1'000'000U);
    EXPECT_NEAR(std::remainder(s.pan_rad, 0.01 * kRadPerDeg), 0, 1e-12);
    const double error = s.pan_rad - truth.at(head.true_ns()[i]).pan_rad;
    error_sum += error;
    error_square_sum += error * error;
    // Stamped stamp_lag_ns after its angles, and it arrives at least the latency after that.
    EXPECT_GE(s.stamps.host_arrival.ns,
              kHostEpoch + head.true_ns()[i] + config.stamp_lag_ns + config.latency_ns);
    if (i > 0) {
      const std::uint64_t step = (s.stamps.device.ticks - samples[i - 1].stamps.device.ticks) & 0xFFFF'FFFFU;
      EXPECT_EQ(step, 10'000U);
      EXPECT_GT(s.stamps.host_arrival.ns, samples[i - 1].stamps.host_arrival.ns);
    }
    moving += (s.status & 0x4) != 0;
  }
  const double n = static_cast<double>(samples.size());
  const double sigma = std::sqrt(error_square_sum / n - std::pow(error_sum / n, 2));
  // Noise and a quantisation of 0.01 degree (uniform: 0.0029 degree rms) together.
  EXPECT_NEAR(sigma / kRadPerDeg, std::hypot(0.005, 0.01 / std::sqrt(12.0)), 0.001);
  EXPECT_GT(moving, 2000);
  // The unit's clock runs 80 ppm fast from its offset.
  const double elapsed_s = static_cast<double>(head.true_ns().back() - head.true_ns().front()) * 1e-9;
  EXPECT_NEAR((static_cast<double>(samples.size() - 1) * 0.01 - elapsed_s) / elapsed_s * 1e6, 80, 1);
}

TEST(SimHead, TheWorldRendersFromTheHeadsPoseAndTheChainMeetsTheFixedCameraAtZero) {
  SimConfig config = testing::small_config();
  const auto fixed = SimWorld::create(config);
  ASSERT_TRUE(fixed) << fixed.error().message;
  const Eigen::Isometry3d at_zero = timesync::vehicle_from_camera((*fixed)->head_chain(), 0, 0);
  EXPECT_LT((at_zero.matrix() - (*fixed)->vehicle_from_left().matrix()).norm(), 1e-12);

  config.head.profile = HeadProfile::kSinusoid;
  auto moving = SimWorld::create(config);
  ASSERT_TRUE(moving) << moving.error().message;
  for (int i = 0; i < 14; ++i) {
    const auto frame = (*moving)->next_frame();
    ASSERT_TRUE(frame) << frame.error().message;
    const GroundTruthFrame& truth = frame->truth;
    EXPECT_NEAR(rotation_deg(truth.vehicle_from_left, (*moving)->vehicle_from_left()),
                std::abs(truth.head.pan_rad) / kRadPerDeg, 1e-6);
    EXPECT_LT((truth.world_from_left.matrix() - (*moving)->world_from_left_at(truth.true_ns).matrix()).norm(),
              1e-9);
    if (i == 13) {
      EXPECT_GT(std::abs(truth.head.pan_rad), 20 * kRadPerDeg);  // 1.3 s: near the swing's top
    }
  }
}

TEST(SimHead, ARefusedConfigNamesItsKey) {
  SimConfig config = testing::small_config();
  config.head.profile = HeadProfile::kSinusoid;
  config.head.pan_frequency_hz = 1;  // 30 degrees at 1 Hz: 188 deg/s
  const auto world = SimWorld::create(config);
  ASSERT_FALSE(world);
  EXPECT_NE(world.error().message.find("head.pan_frequency_hz"), std::string::npos) << world.error().message;
  EXPECT_FALSE(head_profile_from_name("wobble"));
}

}  // namespace head_test
}  // namespace ravon::mocks::sim

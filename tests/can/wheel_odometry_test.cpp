#include "drivers/can/wheel_odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "drivers/can/dsp_protocol.hpp"

using ravon::drivers::can::SteeringMode;
using ravon::drivers::can::WheelGeometry;
using ravon::drivers::can::WheelOdometry;
using ravon::hal::OdometrySample;
using ravon::hal::WheelSample;

namespace {

constexpr double kPi = std::numbers::pi;

WheelGeometry geometry_for(SteeringMode mode) {
  return {.mode = mode,
          .wheel_radius_m = 0.3,
          .ticks_per_revolution = 4096,
          .wheelbase_m = 1.2,
          .track_m = 0.9,
          .effective_track_m = mode == SteeringMode::kSkidSteer ? 1.3 : 0.9};
}

double metres_per_tick(const WheelGeometry& g) {
  return 2 * kPi * g.wheel_radius_m / g.ticks_per_revolution;
}

std::array<std::array<double, 2>, 4> wheel_positions(const WheelGeometry& g) {
  const double x = g.wheelbase_m / 2, y = g.track_m / 2;
  return {{{x, y}, {x, -y}, {-x, y}, {-x, -y}}};
}

// Wheel readings for a rigid rotation by `angle` about the instantaneous centre (cx, cy) in the
// vehicle frame: each wheel points along its path and rolls its arc length. Ticks are rounded from the
// exact cumulative distance, as real encoders count them; steering is exact (its quantisation on the
// wire is the end-to-end test's business).
struct Arc {
  std::array<double, 4> distance_per_rad{};
  std::array<double, 4> steering{};
};

Arc arc_about(const WheelGeometry& g, double cx, double cy) {
  Arc arc;
  const auto positions = wheel_positions(g);
  for (std::size_t w = 0; w < 4; ++w) {
    const double rx = positions[w][0] - cx, ry = positions[w][1] - cy;
    double heading = std::atan2(rx, -ry);
    double distance = std::hypot(rx, ry);
    if (heading > kPi / 2) heading -= kPi, distance = -distance;
    if (heading < -kPi / 2) heading += kPi, distance = -distance;
    arc.distance_per_rad[w] = distance;
    arc.steering[w] = heading;
  }
  return arc;
}

Arc skid_arc(const WheelGeometry& g, double radius) {
  Arc arc;
  const double half = g.effective_track_m / 2;
  arc.distance_per_rad = {radius - half, radius + half, radius - half, radius + half};
  return arc;
}

std::vector<WheelSample> drive_arc(const WheelGeometry& g, const Arc& arc, double total_angle, int steps) {
  std::vector<WheelSample> samples;
  for (int step = 0; step <= steps; ++step) {
    const double angle = total_angle * step / steps;
    WheelSample sample;
    sample.sequence = static_cast<std::uint32_t>(step);
    sample.stamps.device = {.ticks = 10'000ULL * static_cast<std::uint64_t>(step),
                            .ticks_per_second = 1'000'000,
                            .counter_bits = 32};
    for (std::size_t w = 0; w < 4; ++w) {
      sample.ticks[w] = std::llround(arc.distance_per_rad[w] * angle / metres_per_tick(g));
      sample.steering_rad[w] = arc.steering[w];
    }
    samples.push_back(sample);
  }
  return samples;
}

std::vector<WheelSample> drive_straight(const WheelGeometry& g, double metres, int steps) {
  std::vector<WheelSample> samples;
  for (int step = 0; step <= steps; ++step) {
    WheelSample sample;
    sample.sequence = static_cast<std::uint32_t>(step);
    const auto ticks = std::llround(metres * step / steps / metres_per_tick(g));
    sample.ticks = {ticks, ticks, ticks, ticks};
    samples.push_back(sample);
  }
  return samples;
}

OdometrySample integrate(const WheelGeometry& g, const std::vector<WheelSample>& samples) {
  auto odometry = WheelOdometry::create(g);
  EXPECT_TRUE(odometry) << odometry.error().message;
  OdometrySample last;
  for (const auto& sample : samples) last = odometry->update(sample);
  return last;
}

double angle_difference(double a, double b) {
  return std::remainder(a - b, 2 * kPi);
}

class EveryMode : public ::testing::TestWithParam<SteeringMode> {};

}  // namespace

TEST_P(EveryMode, StraightLine) {
  const auto g = geometry_for(GetParam());
  const auto end = integrate(g, drive_straight(g, 25.0, 500));
  EXPECT_NEAR(end.pose.x, 25.0, metres_per_tick(g));
  EXPECT_NEAR(end.pose.y, 0.0, 1e-9);
  EXPECT_NEAR(end.pose.yaw, 0.0, 1e-9);
  EXPECT_NEAR(end.distance_m, 25.0, metres_per_tick(g));
  EXPECT_EQ(end.sequence, 500U);
}

INSTANTIATE_TEST_SUITE_P(Kinematics, EveryMode,
                         ::testing::Values(SteeringMode::kSkidSteer, SteeringMode::kAckermann,
                                           SteeringMode::kFourWheelSteering));

TEST(Kinematics, FourWheelSteeringCircleOfKnownRadius) {
  const auto g = geometry_for(SteeringMode::kFourWheelSteering);
  const double radius = 6.0;
  const auto samples = drive_arc(g, arc_about(g, 0, radius), 2 * kPi, 1000);
  auto odometry = *WheelOdometry::create(g);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto pose = odometry.update(samples[i]).pose;
    const double angle = 2 * kPi * static_cast<double>(i) / 1000;
    // On the circle about (0, R): (R sin a, R (1 - cos a)), heading a.
    ASSERT_NEAR(pose.x, radius * std::sin(angle), 0.02) << i;
    ASSERT_NEAR(pose.y, radius * (1 - std::cos(angle)), 0.02) << i;
    ASSERT_NEAR(angle_difference(pose.yaw, angle), 0.0, 0.003) << i;
  }
}

TEST(Kinematics, AckermannCircleAboutTheRearAxleLine) {
  const auto g = geometry_for(SteeringMode::kAckermann);
  const double radius = 5.0;  // of the rear axle's centre
  const double rear_x = -g.wheelbase_m / 2;
  const auto end = integrate(g, drive_arc(g, arc_about(g, rear_x, radius), kPi, 800));
  // Half a turn about (rear_x, R) takes the vehicle's centre (0, 0) to (2 rear_x, 2 R).
  EXPECT_NEAR(end.pose.x, 2 * rear_x, 0.02);
  EXPECT_NEAR(end.pose.y, 2 * radius, 0.02);
  EXPECT_NEAR(angle_difference(end.pose.yaw, kPi), 0.0, 0.003);
}

TEST(Kinematics, SkidSteerCircleThroughTheEffectiveTrack) {
  const auto g = geometry_for(SteeringMode::kSkidSteer);
  const double radius = 4.0;
  const auto end = integrate(g, drive_arc(g, skid_arc(g, radius), kPi / 2, 400));
  EXPECT_NEAR(end.pose.x, radius, 0.01);
  EXPECT_NEAR(end.pose.y, radius, 0.01);
  EXPECT_NEAR(end.pose.yaw, kPi / 2, 0.002);
}

TEST(Kinematics, SkidSteerTurnsOnTheSpot) {
  const auto g = geometry_for(SteeringMode::kSkidSteer);
  const auto end = integrate(g, drive_arc(g, skid_arc(g, 0.0), 1.5 * kPi, 300));
  EXPECT_NEAR(end.pose.x, 0.0, 1e-3);
  EXPECT_NEAR(end.pose.y, 0.0, 1e-3);
  EXPECT_NEAR(angle_difference(end.pose.yaw, 1.5 * kPi), 0.0, 0.002);
}

TEST(Kinematics, FourWheelSteeringTurnsOnTheSpot) {
  const auto g = geometry_for(SteeringMode::kFourWheelSteering);
  const auto end = integrate(g, drive_arc(g, arc_about(g, 0, 0), -kPi, 300));
  EXPECT_NEAR(end.pose.x, 0.0, 1e-3);
  EXPECT_NEAR(end.pose.y, 0.0, 1e-3);
  EXPECT_NEAR(angle_difference(end.pose.yaw, -kPi), 0.0, 0.003);
}

TEST(Kinematics, CovarianceGrowsWithDistanceAndTurning) {
  const auto g = geometry_for(SteeringMode::kFourWheelSteering);
  auto odometry = *WheelOdometry::create(g);
  double previous_trace = -1;
  for (const auto& sample : drive_straight(g, 10.0, 100)) {
    const auto& c = odometry.update(sample).covariance;
    const double trace = c[0] + c[4] + c[8];
    EXPECT_GT(trace, previous_trace);
    previous_trace = trace;
  }

  auto spinning = *WheelOdometry::create(g);
  OdometrySample end;
  for (const auto& sample : drive_arc(g, arc_about(g, 0, 0), kPi, 100)) end = spinning.update(sample);
  EXPECT_GT(end.covariance[8], 0.5 * kPi * 1e-3);  // yaw variance from the angle turned
  EXPECT_LT(end.covariance[0], 1e-6);              // but almost nothing moved
}

TEST(Kinematics, LeavesOutAnEncoderTheDspFlagsFaulty) {
  const auto g = geometry_for(SteeringMode::kFourWheelSteering);
  auto samples = drive_straight(g, 5.0, 50);
  for (auto& sample : samples) {
    sample.ticks[0] = 7 * sample.ticks[0] + 13;  // nonsense from a broken encoder
    sample.status = ravon::drivers::can::dsp::kEncoderFaultFL;
  }
  const auto end = integrate(g, samples);
  EXPECT_NEAR(end.pose.x, 5.0, metres_per_tick(g));
  EXPECT_NEAR(end.pose.yaw, 0.0, 1e-6);
}

TEST(Kinematics, RefusesImpossibleGeometryNamingTheField) {
  auto g = geometry_for(SteeringMode::kAckermann);
  g.wheelbase_m = -1.0;
  const auto odometry = WheelOdometry::create(g);
  ASSERT_FALSE(odometry);
  EXPECT_EQ(odometry.error().code, ravon::hal::ErrorCode::kConfig);
  EXPECT_NE(odometry.error().message.find("wheelbase_m"), std::string::npos);
}

TEST(Kinematics, PosesCarryTheDspTimeAndTheHostStamp) {
  const auto g = geometry_for(SteeringMode::kFourWheelSteering);
  auto odometry = *WheelOdometry::create(g);
  WheelSample sample;
  sample.stamps.device = {.ticks = 123456, .ticks_per_second = 1'000'000, .counter_bits = 32};
  sample.stamps.host_arrival.ns = 987654321;
  const auto out = odometry.update(sample);
  EXPECT_EQ(out.stamps.device, sample.stamps.device);
  EXPECT_EQ(out.stamps.host_arrival.ns, 987654321);
}

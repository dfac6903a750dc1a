// The encoder DSP model: ticks follow the true path of each wheel (kinematic consistency), slip and spin show
// up as extra ticks, and noise and quantisation stay within their configured size.
#include "mocks/sim/wheels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mocks/sim/trajectory.hpp"

namespace ravon::mocks::sim {
namespace {

constexpr std::int64_t kEpoch = 1'000'000'000'000'000'000;

double metres_per_tick(const WheelConfig& config) {
  return 2 * std::numbers::pi * config.wheel_radius_m / config.ticks_per_revolution;
}

// What each wheel's contact point travels between two times, measured on the true poses: the full distance,
// or for skid steering only the part along the vehicle's heading (what a skid-steer encoder sees).
std::array<double, 4> contact_travel(const Trajectory& trajectory, const WheelSimulator& wheels,
                                     SteeringMode mode, std::int64_t from_ns, std::int64_t to_ns) {
  std::array<double, 4> travel{};
  const auto positions = wheels.wheel_positions();
  for (std::int64_t t = from_ns; t < to_ns; t += Trajectory::kStepNs) {
    const Eigen::Isometry3d a = trajectory.at(t).world_from_vehicle;
    const Eigen::Isometry3d b = trajectory.at(std::min(t + Trajectory::kStepNs, to_ns)).world_from_vehicle;
    for (std::size_t w = 0; w < 4; ++w) {
      const Eigen::Vector3d contact(positions[w][0], positions[w][1], 0);
      const Eigen::Vector3d step = b * contact - a * contact;
      travel[w] += mode == SteeringMode::kSkid ? step.dot(a.linear().col(0)) : step.norm();
    }
  }
  return travel;
}

class SteeringModes : public ::testing::TestWithParam<SteeringMode> {};

TEST_P(SteeringModes, TicksMatchEachWheelsTruePathWithoutNoise) {
  WheelConfig config;
  config.steering = GetParam();
  config.speed_noise = 0;
  const Terrain terrain(41);
  const Trajectory trajectory(Scenario::kTrack20, config, terrain);
  const WheelSimulator wheels(41, config, trajectory, kEpoch);
  const hal::WheelSample& last = wheels.samples().back();
  const auto travel = contact_travel(trajectory, wheels, GetParam(), 0, wheels.true_ns().back());
  for (std::size_t w = 0; w < 4; ++w) {
    const double measured = static_cast<double>(last.ticks[w]) * metres_per_tick(config);
    EXPECT_NEAR(measured, travel[w], 0.005 * travel[w] + metres_per_tick(config)) << "wheel " << w;
    // Without noise the ticks are the ideal distance, floored.
    EXPECT_EQ(last.ticks[w], static_cast<std::int64_t>(
                                 std::floor(wheels.ideal_surface_m().back()[w] / metres_per_tick(config))));
  }
  EXPECT_GT(trajectory.path_length_m(), 18.0);
  EXPECT_LT(trajectory.path_length_m(), 22.0);
}

TEST_P(SteeringModes, SteeringAnglesFollowTheMode) {
  WheelConfig config;
  config.steering = GetParam();
  config.steering_noise_rad = 0;
  const Terrain terrain(42);
  const Trajectory trajectory(Scenario::kTrack20, config, terrain);
  const WheelSimulator wheels(42, config, trajectory, kEpoch);
  // 4 s in, track20 turns left.
  const hal::WheelSample& turning = wheels.up_to(4'000'000'000).back();
  switch (GetParam()) {
    case SteeringMode::kFourWheel:
      EXPECT_GT(turning.steering_rad[0], 0.01);
      EXPECT_LT(turning.steering_rad[2], -0.01);
      EXPECT_NEAR(turning.steering_rad[0], -turning.steering_rad[2], 0.002);
      break;
    case SteeringMode::kAckermannFront:
      EXPECT_GT(turning.steering_rad[0], turning.steering_rad[1]) << "inner wheel steers more";
      EXPECT_GT(turning.steering_rad[1], 0.01);
      EXPECT_EQ(turning.steering_rad[2], 0.0);
      EXPECT_EQ(turning.steering_rad[3], 0.0);
      break;
    case SteeringMode::kSkid:
      for (double angle : turning.steering_rad) EXPECT_EQ(angle, 0.0);
      EXPECT_GT(turning.ticks[1], turning.ticks[0]) << "the outer (right) side runs further";
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, SteeringModes,
                         ::testing::Values(SteeringMode::kFourWheel, SteeringMode::kAckermannFront,
                                           SteeringMode::kSkid));

TEST(SimWheels, NoiseStaysWithinItsConfiguredSize) {
  WheelConfig config;
  config.speed_noise = 0.02;
  const Terrain terrain(43);
  const Trajectory trajectory(Scenario::kLoop, config, terrain);
  const WheelSimulator wheels(43, config, trajectory, kEpoch);
  const auto& ideal = wheels.ideal_surface_m().back();
  // Independent per-sample noise: the relative error of the sum shrinks like sigma / sqrt(samples).
  const double bound = 4 * 0.02 / std::sqrt(static_cast<double>(wheels.samples().size())) + 0.005;
  bool noisy = false;
  for (std::size_t w = 0; w < 4; ++w) {
    const double measured = static_cast<double>(wheels.samples().back().ticks[w]) * metres_per_tick(config);
    EXPECT_NEAR(measured / ideal[w], 1.0, bound) << "wheel " << w;
    noisy |= std::abs(measured - ideal[w]) > 2 * metres_per_tick(config);
  }
  EXPECT_TRUE(noisy);
  EXPECT_GT(trajectory.path_length_m(), 60.0);
  EXPECT_LT(trajectory.path_length_m(), 100.0);
  // The loop closes: it ends near where it started.
  EXPECT_LT(trajectory.at(trajectory.duration_ns()).world_from_vehicle.translation().head<2>().norm(), 3.0);
}

TEST(SimWheels, SlipTurnsTheWheelsFurtherThanTheVehicleMoves) {
  WheelConfig config;
  config.speed_noise = 0;
  const Terrain terrain(44);
  const Trajectory trajectory(Scenario::kSlip, config, terrain);
  const WheelSimulator wheels(44, config, trajectory, kEpoch);
  // The slip scenario is stuck from 10 s to 13 s with the wheels spinning at 0.8 m/s.
  const std::int64_t stuck_from = 10'200'000'000, stuck_to = 12'800'000'000;
  const Eigen::Vector3d before = trajectory.at(stuck_from).world_from_vehicle.translation();
  const Eigen::Vector3d after = trajectory.at(stuck_to).world_from_vehicle.translation();
  EXPECT_LT((after - before).norm(), 1e-6) << "stuck";
  const hal::WheelSample& a = wheels.up_to(stuck_from).back();
  const hal::WheelSample& b = wheels.up_to(stuck_to).back();
  const double spun = static_cast<double>(b.ticks[0] - a.ticks[0]) * metres_per_tick(config);
  EXPECT_NEAR(spun, 0.8 * 2.6, 0.03);
  // From 5 s to 9 s the wheels slip 25%: they roll 1 / (1 - 0.25) times the true path.
  const auto travel = contact_travel(trajectory, wheels, config.steering, 5'100'000'000, 8'900'000'000);
  const double rolled = static_cast<double>(wheels.up_to(8'900'000'000).back().ticks[2] -
                                            wheels.up_to(5'100'000'000).back().ticks[2]) *
                        metres_per_tick(config);
  EXPECT_NEAR(rolled, travel[2] / 0.75, 0.02 * travel[2]);
}

TEST(SimWheels, StopScenarioStandsStill) {
  WheelConfig config;
  const Terrain terrain(45);
  const Trajectory trajectory(Scenario::kStop, config, terrain);
  const WheelSimulator wheels(45, config, trajectory, kEpoch);
  // Standing from 8 s to 13 s.
  EXPECT_LT((trajectory.at(12'900'000'000).world_from_vehicle.translation() -
             trajectory.at(8'100'000'000).world_from_vehicle.translation())
                .norm(),
            1e-6);
  EXPECT_EQ(wheels.up_to(12'900'000'000).back().ticks, wheels.up_to(8'100'000'000).back().ticks);
  EXPECT_GT(trajectory.at(trajectory.duration_ns()).path_length_m,
            trajectory.at(12'900'000'000).path_length_m + 4);
}

}  // namespace
}  // namespace ravon::mocks::sim

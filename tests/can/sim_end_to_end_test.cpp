// End to end on the simulated world: the simulator's encoder DSP (wheel samples on its own wrapping
// clock) -> DSP frames on the mock bus -> decoder -> kinematics, against the simulator's truth.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/wheel_odometry.hpp"
#include "mocks/can/dsp_emitter.hpp"
#include "mocks/can/scripted_can_bus.hpp"
#include "mocks/can/sim_wheel_geometry.hpp"
#include "mocks/sim/terrain.hpp"
#include "mocks/sim/trajectory.hpp"
#include "mocks/sim/wheels.hpp"

using namespace std::chrono_literals;
namespace sim = ravon::mocks::sim;
using ravon::drivers::can::SteeringMode;
using ravon::drivers::can::WheelGeometry;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::uint64_t kSeed = 11;
constexpr std::int64_t kHostEpoch = 1'767'225'600'000'000'000;

struct StackRun {
  std::vector<ravon::hal::WheelSample> decoded;
  std::vector<ravon::hal::OdometrySample> poses;
  ravon::drivers::can::DspDecoderStatistics statistics;
};

StackRun drive_through_the_stack(const sim::WheelSimulator& wheels, const WheelGeometry& geometry) {
  ravon::mocks::can::ScriptedCanBus bus(3 * wheels.samples().size() + 1);
  EXPECT_TRUE(bus.start());
  ravon::mocks::can::DspEmitter emitter(bus);
  for (const auto& sample : wheels.samples()) emitter.emit(sample);
  bus.finish();
  StackRun run;
  ravon::drivers::can::DspDecoder decoder;
  auto odometry = *ravon::drivers::can::WheelOdometry::create(geometry);
  while (const auto frame = bus.receive(100ms)) {
    if (const auto result = decoder.push(*frame); result.sample) {
      run.decoded.push_back(*result.sample);
      run.poses.push_back(odometry.update(*result.sample));
    }
  }
  run.statistics = decoder.statistics();
  return run;
}

ravon::hal::Pose2 planar(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.rotation();
  return {.x = pose.translation().x(), .y = pose.translation().y(), .yaw = std::atan2(r(1, 0), r(0, 0))};
}

double metres_per_tick(const WheelGeometry& g) {
  return 2 * kPi * g.wheel_radius_m / g.ticks_per_revolution;
}

// Wheel surface distance the configured slip adds to the ground path: a slipping wheel rolls
// 1/(1 - slip) times the ground distance, a spinning one spin_mps more.
double slip_excess_m(const sim::Trajectory& trajectory) {
  double excess = 0;
  const double dt = static_cast<double>(sim::Trajectory::kStepNs) * 1e-9;
  for (std::int64_t t = sim::Trajectory::kStepNs / 2; t < trajectory.duration_ns();
       t += sim::Trajectory::kStepNs) {
    const auto state = trajectory.at(t);
    excess += (state.speed_mps * (1 / (1 - state.slip) - 1) + state.spin_mps) * dt;
  }
  return excess;
}

// How much longer the path is on the ground than in the plane the odometry integrates in: the
// terrain's slopes, which planar odometry cannot know of.
double slope_excess_m(const sim::Trajectory& trajectory, std::int64_t from_ns, std::int64_t to_ns) {
  double planar_length = 0;
  Eigen::Vector2d previous = trajectory.at(from_ns).world_from_vehicle.translation().head<2>();
  for (std::int64_t t = from_ns; t <= to_ns; t += sim::Trajectory::kStepNs) {
    const Eigen::Vector2d here = trajectory.at(t).world_from_vehicle.translation().head<2>();
    planar_length += (here - previous).norm();
    previous = here;
  }
  return trajectory.at(to_ns).path_length_m - trajectory.at(from_ns).path_length_m - planar_length;
}

class SimulatedDrive : public ::testing::TestWithParam<sim::SteeringMode> {};

}  // namespace

TEST_P(SimulatedDrive, ProtocolCarriesEverySampleAndTheOdometryFollowsTheTruth) {
  sim::WheelConfig config;
  config.steering = GetParam();
  config.speed_noise = 0;
  config.steering_noise_rad = 0;
  const sim::Terrain terrain(kSeed);
  const sim::Trajectory trajectory(sim::Scenario::kTrack20, config, terrain);
  const sim::WheelSimulator wheels(kSeed, config, trajectory, kHostEpoch);
  const auto geometry = ravon::mocks::can::wheel_geometry_of(config);
  const StackRun run = drive_through_the_stack(wheels, geometry);

  ASSERT_EQ(run.decoded.size(), wheels.samples().size());
  EXPECT_EQ(run.statistics.rejected_total(), 0U);
  EXPECT_EQ(run.statistics.missed_samples, 0U);
  EXPECT_GE(run.statistics.time_wraps, 1U);  // the simulated DSP clock wraps a second into the drive
  const auto& first = wheels.samples().front();
  for (std::size_t i = 0; i < run.decoded.size(); ++i) {
    const auto& sent = wheels.samples()[i];
    const auto& got = run.decoded[i];
    ASSERT_EQ(got.stamps.device, sent.stamps.device) << i;
    for (std::size_t w = 0; w < 4; ++w) {
      ASSERT_EQ(got.ticks[w], sent.ticks[w] - first.ticks[w]) << i;
      ASSERT_NEAR(got.steering_rad[w], sent.steering_rad[w], 1e-9) << i;
    }
  }

  const auto& end = run.poses.back();
  const auto start_truth = planar(trajectory.at(wheels.true_ns().front()).world_from_vehicle);
  const auto end_truth = planar(trajectory.at(wheels.true_ns().back()).world_from_vehicle);
  const double error =
      std::hypot(end.pose.x - (end_truth.x - start_truth.x), end.pose.y - (end_truth.y - start_truth.y));
  const double length = trajectory.path_length_m();
  std::printf(
      "%s, no slip, no noise: path %.2f m, odometry distance %.3f m, end-point error %.3f m (%.2f%%), yaw "
      "error %.4f rad\n",
      to_string(geometry.mode), length, end.distance_m, error, 100 * error / length,
      std::remainder(end.pose.yaw - (end_truth.yaw - start_truth.yaw), 2 * kPi));
  // Quantisation allows a tick of distance and a heading drift of one steering quantum per wheelbase
  // driven; the slopes add their excess length.
  const double heading_drift = config.steering_quantum_rad * length / geometry.wheelbase_m;
  const double bound = slope_excess_m(trajectory, wheels.true_ns().front(), wheels.true_ns().back()) +
                       2 * metres_per_tick(geometry) + 0.5 * heading_drift * length;
  EXPECT_LT(error, bound);
  if (geometry.mode != SteeringMode::kAckermann) {
    // The vehicle origin is the path's reference point: its ground distance is the path length, to
    // within the encoders' floor (a tick) and the steering quantum's effect on the solved motion.
    EXPECT_NEAR(end.distance_m, length, 2 * metres_per_tick(geometry) + config.steering_quantum_rad * length);
  }
}

INSTANTIATE_TEST_SUITE_P(CanEndToEnd, SimulatedDrive,
                         ::testing::Values(sim::SteeringMode::kFourWheel, sim::SteeringMode::kAckermannFront,
                                           sim::SteeringMode::kSkid));

TEST(CanEndToEndSim, OdometryOverrunsByTheConfiguredSlip) {
  sim::WheelConfig config;
  config.speed_noise = 0;
  config.steering_noise_rad = 0;
  const sim::Terrain terrain(kSeed);
  const sim::Trajectory trajectory(sim::Scenario::kSlip, config, terrain);
  const sim::WheelSimulator wheels(kSeed, config, trajectory, kHostEpoch);
  const auto geometry = ravon::mocks::can::wheel_geometry_of(config);
  const StackRun run = drive_through_the_stack(wheels, geometry);
  ASSERT_EQ(run.poses.size(), wheels.samples().size());

  const double length = trajectory.path_length_m();
  const double expected_excess = slip_excess_m(trajectory);
  const double excess = run.poses.back().distance_m - length;
  std::printf(
      "slip scenario: path %.2f m, odometry distance %.3f m, excess %.3f m, from the configured slip %.3f "
      "m\n",
      length, run.poses.back().distance_m, excess, expected_excess);
  EXPECT_GT(expected_excess, 0.5);  // the scenario slips for real
  EXPECT_NEAR(excess, expected_excess, 2 * metres_per_tick(geometry) + config.steering_quantum_rad * length);
}

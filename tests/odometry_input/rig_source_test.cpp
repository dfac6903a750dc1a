// The odometry a rig file describes: none, or the simulated world's DSP through the whole CAN chain into the
// history, whose priors match the simulated vehicle's true motion.
#include "odometry_input/rig_source.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "mocks/sim/terrain.hpp"
#include "mocks/sim/trajectory.hpp"
#include "mocks/sim/wheels.hpp"

namespace ravon::odometry_input {
namespace {

using namespace std::chrono_literals;

rig::RigConfig sim_rig() {
  auto rig = rig::load_rig(RAVON_SOURCE_DIR "/apps/rig/examples/sim.yaml");
  EXPECT_TRUE(rig) << rig.error().message;
  return *rig;
}

TEST(RigSource, NoneIsNoSourceAndAMockBusOnTheSimulationNeedsItsDsp) {
  rig::RigConfig rig = sim_rig();
  auto missing = make_rig_source(rig);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, hal::ErrorCode::kConfig);
  EXPECT_NE(missing.error().message.find("simulated world's DSP"), std::string::npos)
      << missing.error().message;

  rig.can.backend = rig::CanBackend::kNone;
  auto none = make_rig_source(rig);
  ASSERT_TRUE(none) << none.error().message;
  EXPECT_FALSE(none->source);
  EXPECT_EQ(prior_config_of(rig).uncertainty.tilt_sigma_rad_per_m,
            rig.filter.odometry_uncertainty.tilt_sigma_rad_per_m);
}

TEST(RigSource, TheSimulatedDspGivesPriorsThatMatchTheTrueMotion) {
  const rig::RigConfig rig = sim_rig();
  const mocks::sim::SimConfig& world = rig.source.sim;
  const mocks::sim::Terrain terrain(world.seed);
  const mocks::sim::Trajectory trajectory(world.scenario, world.wheels, terrain);
  const mocks::sim::WheelSimulator wheels(world.seed, world.wheels, trajectory,
                                          world.camera_clock.host_epoch_ns);
  auto source = make_rig_source(rig, &wheels);
  ASSERT_TRUE(source) << source.error().message;
  ASSERT_TRUE(source->source);
  EXPECT_EQ(source->finite_samples, wheels.samples().size());
  const FeedConfig config = feed_config_of(*source);
  EXPECT_GT(config.history.capacity, wheels.samples().size());
  auto feed = OdometryFeed::start(std::move(source->source), config);
  ASSERT_TRUE(feed) << feed.error().message;
  (*feed)->wait_for(hal::SystemTime{std::numeric_limits<std::int64_t>::max()}, 30s);
  const FeedStatistics stats = (*feed)->statistics();
  ASSERT_TRUE(stats.finished);
  EXPECT_EQ(stats.samples + stats.rejected, wheels.samples().size());
  EXPECT_GT(stats.samples, wheels.samples().size() * 99 / 100);
  EXPECT_EQ(stats.gaps, 0u);

  // The DSP's clock is mapped onto the simulator's host clock (host_epoch + true time).
  const std::int64_t epoch = world.camera_clock.host_epoch_ns;
  const auto newest = (*feed)->history().newest();
  ASSERT_TRUE(newest && newest->stamps.system);
  EXPECT_NEAR(static_cast<double>(newest->stamps.system->ns - epoch - wheels.true_ns().back()), 0, 5e6);

  const PriorBuilder builder(feed->get(), Eigen::Isometry3d::Identity(), prior_config_of(rig));
  int checked = 0;
  for (std::int64_t t = 1'000'000'000; t + 1'000'000'000 < wheels.true_ns().back(); t += 1'000'000'000) {
    const FramePrior p = builder.build(hal::SystemTime{epoch + t}, hal::SystemTime{epoch + t + 100'000'000});
    ASSERT_EQ(p.reason, NoPrior::kNone) << t << ": " << to_string(p.reason);
    const Eigen::Isometry3d truth =
        trajectory.at(t).world_from_vehicle.inverse() * trajectory.at(t + 100'000'000).world_from_vehicle;
    // Planar odometry on rolling ground: within a few per cent of the step and a few mm sideways.
    EXPECT_NEAR(p.delta->forward_m, truth.translation().x(), 0.05 * std::abs(truth.translation().x()) + 0.003)
        << t;
    EXPECT_NEAR(p.delta->left_m, truth.translation().y(), 0.005) << t;
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

}  // namespace
}  // namespace ravon::odometry_input

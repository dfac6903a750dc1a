// The CAN sources of a rig whose cameras sit on a pan/tilt unit: the simulated world's unit beside its DSP,
// fixed cameras as before, and a unit that nothing reads refused.
#include "odometry_input/rig_head_source.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <limits>

#include "mocks/sim/terrain.hpp"
#include "mocks/sim/trajectory.hpp"

namespace ravon::odometry_input {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

rig::RigConfig sim_rig() {
  auto rig = rig::load_rig(RAVON_SOURCE_DIR "/apps/rig/examples/sim.yaml");
  EXPECT_TRUE(rig) << rig.error().message;
  return *rig;
}

TEST(RigHeadSource, TheSimulatedUnitComesBesideTheSimulatedDsp) {
  rig::RigConfig rig = sim_rig();
  rig.source.sim.head.profile = mocks::sim::HeadProfile::kSinusoid;
  const mocks::sim::SimConfig& world = rig.source.sim;
  const mocks::sim::Terrain terrain(world.seed);
  const mocks::sim::Trajectory trajectory(world.scenario, world.wheels, terrain);
  const mocks::sim::WheelSimulator wheels(world.seed, world.wheels, trajectory,
                                          world.camera_clock.host_epoch_ns);
  const mocks::sim::HeadSimulator unit(world.seed, world.head, trajectory.duration_ns(),
                                       world.camera_clock.host_epoch_ns);
  auto sources = make_rig_sources(rig, &wheels, &unit);
  ASSERT_TRUE(sources) << sources.error().message;
  ASSERT_TRUE(sources->odometry.source);
  EXPECT_EQ(sources->odometry.finite_samples, wheels.samples().size());
  ASSERT_TRUE(sources->head.source);
  EXPECT_EQ(sources->head.finite_samples, unit.samples().size());
  auto feed = HeadFeed::start(std::move(sources->head.source), head_feed_config_of(sources->head));
  ASSERT_TRUE(feed) << feed.error().message;
  (*feed)->wait_for(hal::SystemTime{std::numeric_limits<std::int64_t>::max()}, 30s);
  const HeadFeedStatistics stats = (*feed)->statistics();
  EXPECT_TRUE(stats.finished);
  EXPECT_GT(stats.samples, unit.samples().size() * 99 / 100);

  // The world's unit on the simulation whatever the backend; without it the simulation has no unit.
  rig.can.backend = rig::CanBackend::kNone;
  rig.wheels.reset();
  auto without_can = make_rig_sources(rig, nullptr, &unit);
  ASSERT_TRUE(without_can) << without_can.error().message;
  EXPECT_FALSE(without_can->odometry.source);
  EXPECT_TRUE(without_can->head.source);
  rig.head = hal::PanTiltChain{};
  auto missing = make_rig_sources(rig, nullptr, nullptr);
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error().message, HasSubstr("simulated world's unit"));
}

TEST(RigHeadSource, FixedCamerasHaveNoUnitAndAUnitNeedsABus) {
  const rig::RigConfig fixed = sim_rig();
  auto none = make_rig_sources(fixed, nullptr, nullptr);
  ASSERT_FALSE(none) << "the simulated DSP is still needed, as make_rig_source says";
  EXPECT_THAT(none.error().message, HasSubstr("simulated world's DSP"));
  rig::RigConfig vision_only = fixed;
  vision_only.can.backend = rig::CanBackend::kNone;
  auto neither = make_rig_sources(vision_only, nullptr, nullptr);
  ASSERT_TRUE(neither) << neither.error().message;
  EXPECT_FALSE(neither->odometry.source);
  EXPECT_FALSE(neither->head.source);

  rig::RigConfig gige;
  gige.name = "bench";
  gige.source.kind = rig::SourceKind::kGige;
  gige.head = hal::PanTiltChain{};
  auto unread = make_rig_sources(gige, nullptr, nullptr);
  ASSERT_FALSE(unread);
  EXPECT_EQ(unread.error().code, hal::ErrorCode::kConfig);
  EXPECT_THAT(unread.error().message, HasSubstr("can.backend is none"));
}

}  // namespace
}  // namespace ravon::odometry_input

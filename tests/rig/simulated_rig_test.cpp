// The simulated world's rig file (what ravon-record --sim writes into a recording) reads back into the rig
// that ravon-vo --sim runs, for every scenario and steering mode.
#include "rig/simulated_rig.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using ravon::mocks::sim::Scenario;
using ravon::mocks::sim::SimConfig;
using ravon::mocks::sim::SteeringMode;

SimConfig world(Scenario scenario, SteeringMode steering) {
  SimConfig sim;
  sim.scenario = scenario;
  sim.seed = 7;
  sim.disturbers.coverage = 0.35;
  sim.rig.width = 320;
  sim.rig.height = 240;
  sim.rig.cx = (sim.rig.width - 1) / 2.0;
  sim.rig.cy = (sim.rig.height - 1) / 2.0;
  sim.rig.frame_rate_hz = 20;
  sim.wheels.steering = steering;
  sim.wheels.wheel_radius_m = 0.27;
  sim.wheels.ticks_per_revolution = 4096;
  sim.wheels.track_m = 1.05;
  sim.wheels.latency_ns = 2'250'000;
  sim.camera_clock.latency_ns = 3'125'000;
  return sim;
}

class SimulatedRigFile : public testing::TestWithParam<std::tuple<Scenario, SteeringMode>> {};

TEST_P(SimulatedRigFile, ReadsBackIntoTheRigThatRavonVoRuns) {
  const SimConfig sim = world(std::get<0>(GetParam()), std::get<1>(GetParam()));
  const ravon::rig::RigConfig expected = ravon::rig::simulated_rig(sim);
  const std::string text = ravon::rig::simulated_rig_yaml(sim);
  const auto read = ravon::rig::parse_rig(text, "rig.yaml", std::filesystem::temp_directory_path());
  ASSERT_TRUE(read) << read.error().message << "\n" << text;

  EXPECT_EQ(read->source.kind, ravon::rig::SourceKind::kSim);
  const SimConfig& back = read->source.sim;
  EXPECT_EQ(back.scenario, sim.scenario);
  EXPECT_EQ(back.seed, sim.seed);
  EXPECT_EQ(back.disturbers.coverage, sim.disturbers.coverage);
  EXPECT_EQ(back.rig.width, sim.rig.width);
  EXPECT_EQ(back.rig.height, sim.rig.height);
  EXPECT_EQ(back.rig.cx, sim.rig.cx);
  EXPECT_EQ(back.rig.frame_rate_hz, sim.rig.frame_rate_hz);
  EXPECT_EQ(back.wheels.steering, sim.wheels.steering);
  EXPECT_EQ(back.wheels.wheel_radius_m, sim.wheels.wheel_radius_m);
  EXPECT_EQ(back.wheels.ticks_per_revolution, sim.wheels.ticks_per_revolution);
  EXPECT_EQ(back.wheels.wheelbase_m, sim.wheels.wheelbase_m);
  EXPECT_EQ(back.wheels.track_m, sim.wheels.track_m);

  EXPECT_EQ(read->can.backend, expected.can.backend);
  ASSERT_TRUE(read->wheels);
  EXPECT_EQ(read->wheels->mode, expected.wheels->mode);
  EXPECT_EQ(read->wheels->wheel_radius_m, expected.wheels->wheel_radius_m);
  EXPECT_EQ(read->wheels->ticks_per_revolution, expected.wheels->ticks_per_revolution);
  EXPECT_EQ(read->wheels->track_m, expected.wheels->track_m);
  if (expected.wheels->mode == ravon::drivers::can::SteeringMode::kSkidSteer) {
    EXPECT_EQ(read->wheels->effective_track_m, expected.wheels->effective_track_m);
  }
  EXPECT_EQ(read->time.camera_clock.transport_latency_ns, sim.camera_clock.latency_ns);
  EXPECT_EQ(read->time.dsp_clock.transport_latency_ns, sim.wheels.latency_ns);
  EXPECT_FALSE(read->vehicle_from_camera) << "the world's own mounting, from its calibration";
}

INSTANTIATE_TEST_SUITE_P(EveryScenarioAndSteering, SimulatedRigFile,
                         testing::Combine(testing::Values(Scenario::kTrack20, Scenario::kLoop,
                                                          Scenario::kStop, Scenario::kSlip),
                                          testing::Values(SteeringMode::kSkid, SteeringMode::kAckermannFront,
                                                          SteeringMode::kFourWheel)));

}  // namespace

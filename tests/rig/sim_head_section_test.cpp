// The simulated world's pan/tilt unit in the rig file (source.head), the unit's link latency
// (time.ptu_latency_ms), and the simulated rig's file carrying them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rig/rig_config.hpp"
#include "rig/simulated_rig.hpp"

namespace ravon::rig {
namespace sim_head_section_test {

using mocks::sim::HeadProfile;
using mocks::sim::kRadPerDeg;
using ::testing::HasSubstr;

hal::Result<RigConfig> parse_sim(const std::string& head, const std::string& time = "") {
  return parse_rig("source:\n  kind: sim\n  scenario: track20\n" + head + "can: {backend: none}\n" + time,
                   "rig.yaml", "/rigs");
}

TEST(SimHeadSection, AbsentIsTheFixedHead) {
  auto rig = parse_sim("");
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_EQ(rig->source.sim.head.profile, HeadProfile::kFixed);
  EXPECT_EQ(rig->time.ptu_clock.transport_latency_ns, 0);
  EXPECT_TRUE(require_fixed_cameras(*rig, "ravon-replay"));
}

TEST(SimHeadSection, ReadsTheProfileInDegreesAndMilliseconds) {
  auto rig = parse_sim(
      "  head:\n"
      "    profile: sinusoid\n"
      "    pan_amplitude_deg: 20\n"
      "    pan_frequency_hz: 0.25\n"
      "    tilt_amplitude_deg: 5\n"
      "    tilt_frequency_hz: 0.1\n"
      "    max_rate_deg_s: 50\n"
      "    latency_ms: 2\n"
      "    stamp_lag_ms: -5\n",
      "time: {ptu_latency_ms: 2}\n");
  ASSERT_TRUE(rig) << rig.error().message;
  const mocks::sim::HeadConfig& head = rig->source.sim.head;
  EXPECT_EQ(head.profile, HeadProfile::kSinusoid);
  EXPECT_NEAR(head.pan_amplitude_rad, 20 * kRadPerDeg, 1e-12);
  EXPECT_EQ(head.pan_frequency_hz, 0.25);
  EXPECT_NEAR(head.tilt_amplitude_rad, 5 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(head.max_rate_rad_s, 50 * kRadPerDeg, 1e-12);
  EXPECT_EQ(head.latency_ns, 2'000'000);
  EXPECT_EQ(head.stamp_lag_ns, -5'000'000);
  EXPECT_EQ(rig->time.ptu_clock.transport_latency_ns, 2'000'000);
  EXPECT_FALSE(rig->head) << "the world's own chain comes with the source, as its calibration does";
  const auto refused = require_fixed_cameras(*rig, "ravon-replay");
  ASSERT_FALSE(refused);
  EXPECT_THAT(refused.error().message, HasSubstr("source.head.profile puts the cameras on a pan/tilt unit"));
}

TEST(SimHeadSection, RefusesWhatTheWorldCannotDo) {
  auto named = parse_sim("  head: {profile: circles}\n");
  ASSERT_FALSE(named);
  EXPECT_THAT(named.error().message,
              HasSubstr("source.head.profile: expected one of fixed, sinusoid, steps"));
  auto unknown = parse_sim("  head: {profile: steps, pan_deg: 3}\n");
  ASSERT_FALSE(unknown);
  EXPECT_THAT(unknown.error().message, HasSubstr("source.head.pan_deg"));
  // 45 degrees at 1 Hz swings at 283 degrees a second.
  auto fast = parse_sim("  head: {profile: sinusoid, pan_amplitude_deg: 45, pan_frequency_hz: 1}\n");
  ASSERT_FALSE(fast);
  EXPECT_THAT(fast.error().message, HasSubstr("max_rate"));
  auto lag = parse_sim("  head: {profile: sinusoid, stamp_lag_ms: 5000}\n");
  ASSERT_FALSE(lag);
  EXPECT_THAT(lag.error().message, HasSubstr("source.head.stamp_lag_ms: must lie in [-1000, 1000] ms"));
  auto fixed = parse_sim("  head: {profile: sinusoid}\n",
                         "extrinsics:\n  vehicle_from_camera: {translation_m: [1, 0, 1]}\n");
  ASSERT_FALSE(fixed);
  EXPECT_THAT(fixed.error().message,
              HasSubstr("extrinsics: given, but source.head moves the simulated cameras"));
  auto latency = parse_sim("", "time: {ptu_latency_ms: -1}\n");
  ASSERT_FALSE(latency);
  EXPECT_THAT(latency.error().message, HasSubstr("time.ptu_latency_ms"));
}

TEST(SimHeadSection, TheSimulatedRigsFileCarriesAMovingHead) {
  mocks::sim::SimConfig sim;
  sim.head.profile = HeadProfile::kSteps;
  sim.head.pan_amplitude_rad = 25 * kRadPerDeg;
  sim.head.step_period_s = 2;
  sim.head.latency_ns = 1'500'000;
  sim.head.stamp_lag_ns = 10'000'000;
  const RigConfig expected = simulated_rig(sim);
  EXPECT_EQ(expected.time.ptu_clock.transport_latency_ns, sim.head.latency_ns);
  const std::string text = simulated_rig_yaml(sim);
  auto read = parse_rig(text, "rig.yaml", "/rigs");
  ASSERT_TRUE(read) << read.error().message << "\n" << text;
  const mocks::sim::HeadConfig& head = read->source.sim.head;
  EXPECT_EQ(head.profile, HeadProfile::kSteps);
  EXPECT_NEAR(head.pan_amplitude_rad, sim.head.pan_amplitude_rad, 1e-12);
  EXPECT_EQ(head.step_period_s, sim.head.step_period_s);
  EXPECT_NEAR(head.max_rate_rad_s, sim.head.max_rate_rad_s, 1e-12);
  EXPECT_EQ(head.latency_ns, sim.head.latency_ns);
  EXPECT_EQ(head.stamp_lag_ns, sim.head.stamp_lag_ns);
  EXPECT_EQ(read->time.ptu_clock.transport_latency_ns, sim.head.latency_ns);
  EXPECT_EQ(simulated_rig_yaml(mocks::sim::SimConfig{}).find("head"), std::string::npos)
      << "a fixed head writes no keys";
}

}  // namespace sim_head_section_test
}  // namespace ravon::rig

// The shipped rig files (apps/rig/examples) load, and say what the components they stand for expect.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "mocks/dataset/opencv_stereo_calibration.hpp"
#include "rig/rig_config.hpp"

namespace ravon::rig {
namespace {

const std::filesystem::path kExamples = std::filesystem::path(RAVON_SOURCE_DIR) / "apps/rig/examples";

RigConfig load_example(const std::string& name) {
  auto rig = load_rig(kExamples / name);
  EXPECT_TRUE(rig) << (rig ? "" : rig.error().message);
  return rig ? *rig : RigConfig{};
}

TEST(RigExamples, SimRunsTheSimulatedWorldWithItsOwnWheelsAndLatencies) {
  const RigConfig rig = load_example("sim.yaml");
  EXPECT_EQ(rig.source.kind, SourceKind::kSim);
  EXPECT_EQ(rig.can.backend, CanBackend::kMock);
  EXPECT_FALSE(rig.cameras);
  EXPECT_FALSE(rig.calibration);
  ASSERT_TRUE(rig.wheels);
  const mocks::sim::SimConfig simulator_defaults;
  EXPECT_DOUBLE_EQ(rig.wheels->wheel_radius_m, simulator_defaults.wheels.wheel_radius_m);
  EXPECT_DOUBLE_EQ(rig.wheels->ticks_per_revolution, simulator_defaults.wheels.ticks_per_revolution);
  EXPECT_DOUBLE_EQ(rig.wheels->wheelbase_m, simulator_defaults.wheels.wheelbase_m);
  EXPECT_DOUBLE_EQ(rig.wheels->track_m, simulator_defaults.wheels.track_m);
  EXPECT_EQ(rig.time.camera_clock.transport_latency_ns, simulator_defaults.camera_clock.latency_ns);
  EXPECT_EQ(rig.time.dsp_clock.transport_latency_ns, simulator_defaults.wheels.latency_ns);
  EXPECT_EQ(rig.time.ptu_clock.transport_latency_ns, simulator_defaults.head.latency_ns);
  EXPECT_TRUE(mocks::sim::validate(rig.source.sim));
}

TEST(RigExamples, BenchUsesLoopbackCamerasAndTheSimulatedWorldsCalibration) {
  const RigConfig rig = load_example("bench.yaml");
  EXPECT_EQ(rig.source.kind, SourceKind::kGige);
  ASSERT_TRUE(rig.cameras);
  EXPECT_EQ(rig.cameras->left.id, "127.0.0.2");
  EXPECT_EQ(rig.cameras->right.id, "127.0.0.3");
  const auto loopback = aravis::TransportConfig::loopback();
  EXPECT_EQ(rig.cameras->transport.packet_socket_disabled, loopback.packet_socket_disabled);
  EXPECT_EQ(rig.cameras->transport.socket_buffer_auto, loopback.socket_buffer_auto);
  EXPECT_EQ(rig.can.backend, CanBackend::kSlcan);
  ASSERT_TRUE(rig.calibration);
  EXPECT_EQ(rig.calibration->path, kExamples / "bench_calibration.yaml");
  auto calibration = mocks::dataset::load_opencv_stereo_calibration(rig.calibration->path);
  ASSERT_TRUE(calibration) << calibration.error().message;
  const mocks::sim::RigConfig simulated_camera;
  EXPECT_EQ(calibration->left.width, simulated_camera.width);
  EXPECT_DOUBLE_EQ(calibration->left.fx, simulated_camera.fx);
  EXPECT_NEAR(-calibration->right_from_left.translation[0], simulated_camera.baseline_m, 1e-12);
  ASSERT_TRUE(rig.vehicle_from_camera);
  const auto& t = rig.vehicle_from_camera->translation;
  EXPECT_DOUBLE_EQ(t[0], simulated_camera.camera_forward_m);
  EXPECT_DOUBLE_EQ(t[1], simulated_camera.baseline_m / 2);
  EXPECT_DOUBLE_EQ(t[2], simulated_camera.camera_height_m);
  // The optical axis (third column) dips by the simulated camera's pitch.
  const auto& r = rig.vehicle_from_camera->rotation;
  EXPECT_NEAR(std::asin(-r[8]), simulated_camera.camera_pitch_down_rad, 1e-6);
}

TEST(RigExamples, VehicleTemplateHasFourWheelSteeringOnSocketCanAndAnNtpBound) {
  const RigConfig rig = load_example("vehicle.yaml");
  EXPECT_EQ(rig.can.backend, CanBackend::kSocketCan);
  EXPECT_EQ(rig.can.socketcan.interface, "can0");
  ASSERT_TRUE(rig.wheels);
  EXPECT_EQ(rig.wheels->mode, drivers::can::SteeringMode::kFourWheelSteering);
  ASSERT_TRUE(rig.cameras);
  EXPECT_THAT(rig.cameras->left.id, ::testing::HasSubstr("PLACEHOLDER"));
  EXPECT_EQ(rig.cameras->left.trigger_source, std::optional<std::string>("Line1"));
  EXPECT_FALSE(rig.cameras->left.frame_rate_hz);
  ASSERT_TRUE(rig.time.ntp);
  EXPECT_DOUBLE_EQ(rig.time.ntp->max_error_s, 0.010);
  ASSERT_TRUE(rig.calibration);
  EXPECT_EQ(rig.calibration->path, kExamples / "calibration/stereo.yaml");
}

}  // namespace
}  // namespace ravon::rig

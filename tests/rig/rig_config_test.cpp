// parse_rig: every problem of a rig file comes back with file, line, column and key path.
#include "rig/rig_config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace ravon::rig {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kMinimal =
    "source:\n"
    "  kind: sim\n"
    "  scenario: track20\n"
    "can:\n"
    "  backend: none\n";

hal::Result<RigConfig> parse(const std::string& text) {
  return parse_rig(text, "rig.yaml", "/rigs");
}

std::string error_of(const std::string& text) {
  auto rig = parse(text);
  EXPECT_FALSE(rig) << "expected an error for:\n" << text;
  if (rig) return "";
  EXPECT_EQ(rig.error().code, hal::ErrorCode::kConfig);
  return rig.error().message;
}

TEST(ParseRig, MinimalFileKeepsEveryDefault) {
  auto rig = parse(kMinimal);
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_EQ(rig->source.kind, SourceKind::kSim);
  EXPECT_EQ(rig->can.backend, CanBackend::kNone);
  EXPECT_EQ(rig->vo.ransac.hypotheses, vo::RansacParams{}.hypotheses);
  EXPECT_EQ(rig->filter.gate.gate_sigmas, vo::GateParams{}.gate_sigmas);
  EXPECT_EQ(rig->time.pairing.max_wait_ns, timesync::FramePairerConfig{}.max_wait_ns);
  EXPECT_FALSE(rig->time.ntp);
}

TEST(ParseRig, UnknownKeyNamesItsLineAndPath) {
  EXPECT_THAT(error_of(std::string(kMinimal) + "vo:\n  ransac:\n    hypothesis: 100\n"),
              HasSubstr("rig.yaml:8:5: vo.ransac.hypothesis: unknown key"));
}

TEST(ParseRig, WrongTypeNamesItsLineAndPath) {
  EXPECT_THAT(error_of(std::string(kMinimal) + "time:\n  pairing_wait_ms: soon\n"),
              HasSubstr("rig.yaml:7:20: time.pairing_wait_ms: expected a number, got 'soon'"));
}

TEST(ParseRig, MissingRequiredValueNamesTheSection) {
  EXPECT_THAT(error_of("source:\n  kind: sim\n  scenario: loop\ncan:\n  backend: socketcan\n"),
              HasSubstr("rig.yaml:5:3: can.interface: required key is missing"));
}

TEST(ParseRig, BadEnumListsTheAllowedNames) {
  EXPECT_THAT(
      error_of("source:\n  kind: sim\n  scenario: track20\ncan:\n  backend: vcan\n"),
      HasSubstr("rig.yaml:5:12: can.backend: expected one of socketcan, slcan, mock, none, got 'vcan'"));
}

TEST(ParseRig, EveryProblemIsReportedTogether) {
  const std::string message = error_of(
      "source:\n  kind: sim\n  scenario: dune\ncan:\n  backend: none\nvo:\n  detector:\n    bucket_cols: 0\n"
      "filter:\n  gate_sigmas: many\n");
  EXPECT_THAT(message,
              HasSubstr("rig.yaml:3:13: source.scenario: expected one of track20, loop, stop, slip"));
  EXPECT_THAT(message, HasSubstr("rig.yaml:8:18: vo.detector.bucket_cols: must be positive, got 0"));
  EXPECT_THAT(message, HasSubstr("rig.yaml:10:16: filter.gate_sigmas: expected a number"));
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 2) << message;
}

TEST(ParseRig, TheGatesSampleBudgetIsReadAndAConfidenceAboveOneRefused) {
  auto rig = parse(std::string(kMinimal) + "filter:\n  hypotheses: 150\n  max_hypotheses: 600\n");
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_EQ(rig->filter.gate.hypotheses, 150);
  EXPECT_EQ(rig->filter.gate.max_hypotheses, 600);
  EXPECT_THAT(error_of(std::string(kMinimal) + "filter:\n  hypothesis_confidence: 1.5\n"),
              HasSubstr("rig.yaml:7:26: filter.hypothesis_confidence: must lie in [0, 1], got 1.5"));
}

TEST(ParseRig, TheDistrustsBoundBeyondWheelErrorsIsReadAndANegativeOneRefused) {
  auto rig = parse(std::string(kMinimal) + "filter:\n  max_beyond_wheels_mahalanobis2: 13.3\n");
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_DOUBLE_EQ(rig->filter.gate.max_beyond_wheels_mahalanobis2, 13.3);
  EXPECT_THAT(error_of(std::string(kMinimal) + "filter:\n  max_beyond_wheels_mahalanobis2: -1\n"),
              HasSubstr("filter.max_beyond_wheels_mahalanobis2: must be positive, got -1"));
}

TEST(ParseRig, GeometryRefusedByWheelGeometryValidateIsReportedAtTheWheelsKey) {
  const std::string message = error_of(
      "source:\n  kind: sim\n  scenario: track20\ncan:\n  backend: mock\n"
      "wheels:\n  mode: ackermann\n  wheel_radius_m: 0.3\n  ticks_per_revolution: 1024\n  wheelbase_m: -1.2\n"
      "  track_m: 0.9\n");
  EXPECT_THAT(message, HasSubstr("rig.yaml:7:3: wheels: "));
  EXPECT_THAT(message, HasSubstr("wheelbase"));
}

TEST(ParseRig, WheelsDriveTheSimulatedVehicle) {
  auto rig = parse(
      "source:\n  kind: sim\n  scenario: track20\ncan:\n  backend: mock\n"
      "wheels:\n  mode: skid\n  wheel_radius_m: 0.25\n  ticks_per_revolution: 500\n  wheelbase_m: 1.0\n"
      "  track_m: 0.8\n  effective_track_m: 1.1\n");
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_EQ(rig->source.sim.wheels.steering, mocks::sim::SteeringMode::kSkid);
  EXPECT_EQ(rig->source.sim.wheels.ticks_per_revolution, 500);
  EXPECT_DOUBLE_EQ(rig->source.sim.wheels.wheel_radius_m, 0.25);
  EXPECT_DOUBLE_EQ(rig->wheels->effective_track_m, 1.1);
}

TEST(ParseRig, RelativePathsResolveAgainstTheRigFilesFolder) {
  auto rig = parse(
      "source:\n  kind: kitti\n  folder: data/06\ncalibration:\n  format: kitti\n  path: ../calib/calib.txt\n"
      "  image_size: [1226, 370]\ncan:\n  backend: none\n");
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_EQ(rig->source.folder, std::filesystem::path("/rigs/data/06"));
  ASSERT_TRUE(rig->calibration);
  EXPECT_EQ(rig->calibration->path, std::filesystem::path("/calib/calib.txt"));
  EXPECT_EQ(rig->calibration->width, 1226);
}

TEST(ParseRig, AbsolutePathsStayAsGiven) {
  auto rig = parse("source:\n  kind: asl\n  folder: /data/V1_01\ncan:\n  backend: none\n");
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_EQ(rig->source.folder, std::filesystem::path("/data/V1_01"));
}

TEST(ParseRig, KittiCalibrationNeedsTheImageSize) {
  EXPECT_THAT(
      error_of("source:\n  kind: kitti\n  folder: seq\ncalibration:\n  format: kitti\n  path: calib.txt\n"
               "can:\n  backend: none\n"),
      HasSubstr("calibration.image_size: required key is missing"));
}

TEST(ParseRig, CamerasNeedGigeAndGigeNeedsCamerasCalibrationAndExtrinsics) {
  EXPECT_THAT(error_of(std::string(kMinimal) + "cameras:\n  left: {id: L}\n  right: {id: R}\n"),
              HasSubstr("rig.yaml:7:3: cameras: used only when source.kind is gige, not sim"));
  const std::string message = error_of("source:\n  kind: gige\ncan:\n  backend: none\n");
  EXPECT_THAT(message, HasSubstr("cameras: required when source.kind is gige"));
  EXPECT_THAT(message, HasSubstr("calibration: required when source.kind is gige"));
  EXPECT_THAT(message, HasSubstr("extrinsics: required when source.kind is gige"));
}

TEST(ParseRig, CameraTakesARateOrATriggerNotBoth) {
  EXPECT_THAT(
      error_of(
          "source: {kind: gige}\ncan: {backend: none}\ncalibration: {format: opencv, path: c.yaml}\n"
          "extrinsics: {vehicle_from_camera: {translation_m: [0, 0, 1]}}\n"
          "cameras:\n  left: {id: L, rate_hz: 10, trigger: Line1}\n  right: {id: R, pixel_format: RGB8}\n"),
      ::testing::AllOf(
          HasSubstr("cameras.left.trigger: give either rate_hz (free-running) or trigger"),
          HasSubstr("rig.yaml:7:32: cameras.right.pixel_format: expected one of Mono8, Mono16")));
}

TEST(ParseRig, SocketCanRefusesABitRateItCannotSet) {
  EXPECT_THAT(error_of(std::string("source: {kind: asl, folder: x}\n") +
                       "can: {backend: socketcan, interface: can1, bitrate: 500000}\n"
                       "wheels: {mode: skid, wheel_radius_m: 0.3, ticks_per_revolution: 1, wheelbase_m: 1, "
                       "track_m: 1}\n"),
              HasSubstr("can.bitrate: SocketCAN takes the bit rate from the interface (ip link set can1"));
}

TEST(ParseRig, SlcanBitRateMustBeAStandardOne) {
  EXPECT_THAT(error_of("source: {kind: recording, folder: r}\ncan: {backend: slcan, device: /dev/ttyACM0, "
                       "bitrate: 300000}\n"),
              HasSubstr("rig.yaml:2:54: can.bitrate: expected a standard CAN bit rate"));
}

TEST(ParseRig, MockCanNeedsFramesFromSomewhere) {
  EXPECT_THAT(error_of("source: {kind: kitti, folder: k}\ncan: {backend: mock}\n"
                       "wheels: {mode: skid, wheel_radius_m: 0.3, ticks_per_revolution: 1, wheelbase_m: 1, "
                       "track_m: 1}\n"),
              HasSubstr("can: backend mock needs can.replay"));
}

TEST(ParseRig, NonFiniteAndOutOfRangeNumbersAreRefused) {
  const std::string message =
      error_of(std::string(kMinimal) + "time:\n  camera_latency_ms: .nan\n  dsp_latency_ms: -3\n");
  EXPECT_THAT(message, HasSubstr("time.camera_latency_ms: expected finite numbers"));
  EXPECT_THAT(message, HasSubstr("time.dsp_latency_ms: must lie in [0, "));
}

TEST(ParseRig, TimeSettingsReachTheTimesyncConfigs) {
  auto rig = parse(std::string(kMinimal) +
                   "time:\n  camera_latency_ms: 2.5\n  dsp_latency_ms: 0.75\n  pairing_wait_ms: 30\n"
                   "  ntp: {max_error_ms: 5, port: 11323}\n");
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_EQ(rig->time.camera_clock.transport_latency_ns, 2'500'000);
  EXPECT_EQ(rig->time.dsp_clock.transport_latency_ns, 750'000);
  EXPECT_EQ(rig->time.pairing.max_wait_ns, 30'000'000);
  ASSERT_TRUE(rig->time.ntp);
  EXPECT_DOUBLE_EQ(rig->time.ntp->max_error_s, 0.005);
  EXPECT_EQ(rig->time.ntp->port, 11323);
}

TEST(ParseRig, MountingAnglesTurnTheForwardLookingCamera) {
  auto rig = parse(std::string(kMinimal) +
                   "extrinsics:\n  vehicle_from_camera:\n    translation_m: [1, 2, 3]\n    pitch_deg: 90\n");
  ASSERT_TRUE(rig) << rig.error().message;
  ASSERT_TRUE(rig->vehicle_from_camera);
  const auto& r = rig->vehicle_from_camera->rotation;
  // Looking straight down: the optical axis (z, third column) is the vehicle's -z, and the image's x
  // (first column) still points to the vehicle's right (-y).
  EXPECT_NEAR(r[2], 0, 1e-12);
  EXPECT_NEAR(r[5], 0, 1e-12);
  EXPECT_NEAR(r[8], -1, 1e-12);
  EXPECT_NEAR(r[3], -1, 1e-12);
  EXPECT_DOUBLE_EQ(rig->vehicle_from_camera->translation[2], 3);
}

TEST(ParseRig, SimulatorValidationIsReportedAtTheSource) {
  EXPECT_THAT(error_of("source:\n  kind: sim\n  scenario: track20\n  width: 100000\ncan:\n  backend: none\n"),
              HasSubstr("rig.yaml:2:3: source: sim config: "));
}

TEST(ParseRig, SyntaxErrorAndScalarTopAreErrorsNotCrashes) {
  EXPECT_THAT(error_of("source: [\n"), HasSubstr("rig.yaml:"));
  EXPECT_THAT(error_of("42\n"), HasSubstr("(top): expected a map of keys"));
  EXPECT_THAT(error_of(""), HasSubstr("source: required key is missing"));
}

TEST(ParseRig, AbsentOrMisshapenSectionIsReportedOnceNotPerKey) {
  const std::string message = error_of("source:\n  kind: sim\n  scenario: track20\ncameras: 7\n");
  EXPECT_THAT(message, HasSubstr("rig.yaml:4:10: cameras: expected a map of keys"));
  EXPECT_THAT(message, HasSubstr("can: required key is missing"));
  EXPECT_THAT(message, Not(HasSubstr("cameras.left")));
  EXPECT_THAT(message, Not(HasSubstr("can.backend")));
}

TEST(ParseRig, DdsNamesDefaultToRos2sAndAreRead) {
  auto defaults = parse(kMinimal);
  ASSERT_TRUE(defaults) << defaults.error().message;
  EXPECT_TRUE(defaults->dds.publish);
  EXPECT_EQ(defaults->dds.vo_topic, "/vo/odom");
  EXPECT_EQ(defaults->dds.tf_topic, "/tf");
  EXPECT_EQ(defaults->dds.odom_frame, "odom");
  EXPECT_EQ(defaults->dds.base_frame, "base_link");
  auto rig = parse(std::string(kMinimal) +
                   "dds:\n  publish: false\n  vo_topic: /robot/vo/odom\n  status_topic: /robot/vo/status\n"
                   "  tf_topic: /robot/tf\n  odom_frame: vo_odom\n  base_frame: chassis\n");
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_FALSE(rig->dds.publish);
  EXPECT_EQ(rig->dds.vo_topic, "/robot/vo/odom");
  EXPECT_EQ(rig->dds.status_topic, "/robot/vo/status");
  EXPECT_EQ(rig->dds.tf_topic, "/robot/tf");
  EXPECT_EQ(rig->dds.odom_frame, "vo_odom");
  EXPECT_EQ(rig->dds.base_frame, "chassis");
}

TEST(ParseRig, DdsRefusesRelativeTopicsAndSlashedOrEqualFrames) {
  const std::string error =
      error_of(std::string(kMinimal) + "dds:\n  vo_topic: vo/odom\n  odom_frame: /odom\n  base_frame: ''\n");
  EXPECT_THAT(error, HasSubstr("dds.vo_topic: expected an absolute ROS 2 topic name"));
  EXPECT_THAT(error, HasSubstr("dds.odom_frame: expected a frame id"));
  EXPECT_THAT(error, HasSubstr("dds.base_frame: expected a frame id"));
  EXPECT_THAT(error_of(std::string(kMinimal) + "dds:\n  base_frame: odom\n"),
              HasSubstr("dds.base_frame: must differ from odom_frame"));
}

TEST(ParseRig, DdsSecurityNamesAKeystoreBesideTheRigAndAnEnclave) {
  auto unsecured = parse(kMinimal);
  ASSERT_TRUE(unsecured) << unsecured.error().message;
  EXPECT_TRUE(unsecured->dds.security.keystore.empty());
  EXPECT_TRUE(unsecured->dds.security.enclave.empty());
  auto rig = parse(std::string(kMinimal) + "dds:\n  security:\n    keystore: keys\n    enclave: /ravon/vo\n");
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_EQ(rig->dds.security.keystore, std::filesystem::path("/rigs/keys"));
  EXPECT_EQ(rig->dds.security.enclave, "/ravon/vo");
}

TEST(ParseRig, DdsSecurityRefusesAHalfSettingAndARelativeEnclave) {
  EXPECT_THAT(error_of(std::string(kMinimal) + "dds:\n  security:\n    keystore: keys\n"),
              HasSubstr("dds.security: needs both keystore and enclave"));
  EXPECT_THAT(
      error_of(std::string(kMinimal) + "dds:\n  security:\n    keystore: keys\n    enclave: ravon/vo\n"),
      HasSubstr("dds.security.enclave: expected a ROS 2 enclave name"));
}

TEST(LoadRig, MissingFileIsAnIoError) {
  auto rig = load_rig("/nonexistent/rig.yaml");
  ASSERT_FALSE(rig);
  EXPECT_EQ(rig.error().code, hal::ErrorCode::kIo);
}

}  // namespace
}  // namespace ravon::rig

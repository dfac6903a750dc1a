// The rig file's head: section: read into hal::PanTiltChain, refused with the key and line that are wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rig/rig_config.hpp"

namespace ravon::rig {
namespace head_section_test {

using ::testing::HasSubstr;

constexpr const char* kHeadMinimal =
    "source:\n"
    "  kind: sim\n"
    "  scenario: track20\n"
    "can:\n"
    "  backend: none\n";

constexpr double kRadPerDegree = std::numbers::pi / 180;

hal::Result<RigConfig> parse_head(const std::string& text) {
  return parse_rig(std::string(kHeadMinimal) + text, "rig.yaml", "/rigs");
}

std::string head_error_of(const std::string& text) {
  auto rig = parse_head(text);
  EXPECT_FALSE(rig) << "expected an error for:\n" << text;
  if (rig) return "";
  EXPECT_EQ(rig.error().code, hal::ErrorCode::kConfig);
  return rig.error().message;
}

TEST(HeadSection, AbsentMeansFixedCameras) {
  auto rig = parse_head("");
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_FALSE(rig->head);
}

TEST(HeadSection, IsReadIntoThePanTiltChain) {
  auto rig = parse_head(
      "head:\n"
      "  vehicle_from_base: {translation_m: [1, 0, 0.5], yaw_deg: 90}\n"
      "  pan_axis: [0, 0, 1]\n"
      "  pan_from_tilt_joint: {translation_m: [0.05, 0, 0.2]}\n"
      "  tilt_axis: [0, 0.7071, 0.7071]\n"
      "  tilt_from_camera: {translation_m: [0.1, 0, 0]}\n"
      "  pan_limits_deg: [-90, 90]\n"
      "  tilt_limits_deg: [-20, 30]\n");
  ASSERT_TRUE(rig) << rig.error().message;
  ASSERT_TRUE(rig->head);
  EXPECT_FALSE(rig->vehicle_from_camera);
  const hal::PanTiltChain& chain = *rig->head;
  EXPECT_EQ(chain.vehicle_from_base.translation, (std::array<double, 3>{1, 0, 0.5}));
  // A body frame turned 90 degrees left: its x is the vehicle's y (first column), its y the vehicle's -x.
  EXPECT_NEAR(chain.vehicle_from_base.rotation[0], 0, 1e-12);
  EXPECT_NEAR(chain.vehicle_from_base.rotation[3], 1, 1e-12);
  EXPECT_NEAR(chain.vehicle_from_base.rotation[1], -1, 1e-12);
  EXPECT_EQ(chain.pan_axis, (std::array<double, 3>{0, 0, 1}));
  EXPECT_EQ(chain.pan_from_tilt_joint.translation, (std::array<double, 3>{0.05, 0, 0.2}));
  EXPECT_EQ(chain.pan_from_tilt_joint.rotation, hal::RigidTransform{}.rotation);
  // A rounded axis is normalised.
  EXPECT_NEAR(chain.tilt_axis[1], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(std::hypot(chain.tilt_axis[0], chain.tilt_axis[1], chain.tilt_axis[2]), 1, 1e-15);
  // The camera, as in extrinsics, looks along its parent's x: optical axis (third column) = x, image x = -y.
  const auto& camera = chain.tilt_from_camera.rotation;
  EXPECT_NEAR(camera[2], 1, 1e-12);
  EXPECT_NEAR(camera[3], -1, 1e-12);
  EXPECT_DOUBLE_EQ(chain.tilt_from_camera.translation[0], 0.1);
  EXPECT_DOUBLE_EQ(chain.pan_min_rad, -90 * kRadPerDegree);
  EXPECT_DOUBLE_EQ(chain.pan_max_rad, 90 * kRadPerDegree);
  EXPECT_DOUBLE_EQ(chain.tilt_min_rad, -20 * kRadPerDegree);
  EXPECT_DOUBLE_EQ(chain.tilt_max_rad, 30 * kRadPerDegree);
}

TEST(HeadSection, OptionalKeysKeepTheChainsDefaults) {
  auto rig = parse_head(
      "head:\n"
      "  vehicle_from_base: {translation_m: [1, 0, 0.5]}\n"
      "  tilt_from_camera: {translation_m: [0.1, 0, 0]}\n");
  ASSERT_TRUE(rig) << rig.error().message;
  ASSERT_TRUE(rig->head);
  const hal::PanTiltChain defaults;
  EXPECT_EQ(rig->head->pan_axis, defaults.pan_axis);
  EXPECT_EQ(rig->head->tilt_axis, defaults.tilt_axis);
  EXPECT_EQ(rig->head->pan_from_tilt_joint.translation, defaults.pan_from_tilt_joint.translation);
  EXPECT_EQ(rig->head->pan_from_tilt_joint.rotation, defaults.pan_from_tilt_joint.rotation);
  EXPECT_EQ(rig->head->pan_max_rad, defaults.pan_max_rad);
  EXPECT_EQ(rig->head->tilt_min_rad, defaults.tilt_min_rad);
}

TEST(HeadSection, AMissingKeyIsNamedWithItsLine) {
  const std::string message = head_error_of(
      "head:\n"
      "  vehicle_from_base: {yaw_deg: 10}\n"
      "  pan_axis: [0, 0, 1]\n");
  EXPECT_THAT(message,
              HasSubstr("rig.yaml:7:22: head.vehicle_from_base.translation_m: required key is missing"));
  EXPECT_THAT(message, HasSubstr("rig.yaml:7:3: head.tilt_from_camera: required key is missing"));
}

TEST(HeadSection, ABadAxisIsNamedWithItsLine) {
  const std::string message = head_error_of(
      "head:\n"
      "  vehicle_from_base: {translation_m: [1, 0, 0.5]}\n"
      "  pan_axis: [0, 0, 0]\n"
      "  tilt_axis: [0, 1]\n"
      "  tilt_from_camera: {translation_m: [0.1, 0, 0]}\n");
  EXPECT_THAT(message, HasSubstr("rig.yaml:8:13: head.pan_axis: expected a unit vector [x, y, z], got one of "
                                 "length 0"));
  EXPECT_THAT(message, HasSubstr("rig.yaml:9:14: head.tilt_axis: expected a unit vector [x, y, z]"));
}

TEST(HeadSection, SwappedLimitsAreNamedWithTheirLine) {
  EXPECT_THAT(head_error_of("head:\n"
                            "  vehicle_from_base: {translation_m: [1, 0, 0.5]}\n"
                            "  tilt_from_camera: {translation_m: [0.1, 0, 0]}\n"
                            "  tilt_limits_deg: [15, -15]\n"),
              HasSubstr("rig.yaml:9:20: head.tilt_limits_deg: expected [min, max] in degrees"));
}

TEST(HeadSection, TogetherWithExtrinsicsIsRefusedAtTheHeadKey) {
  EXPECT_THAT(head_error_of("extrinsics:\n"
                            "  vehicle_from_camera: {translation_m: [1, 0, 1]}\n"
                            "head:\n"
                            "  vehicle_from_base: {translation_m: [1, 0, 0.5]}\n"
                            "  tilt_from_camera: {translation_m: [0.1, 0, 0]}\n"),
              HasSubstr("rig.yaml:9:3: head: given together with extrinsics, which it replaces"));
}

TEST(HeadSection, StandsInForTheExtrinsicsThatGigeCamerasNeed) {
  auto rig = parse_rig(
      "source: {kind: gige}\ncan: {backend: none}\ncalibration: {format: opencv, path: c.yaml}\n"
      "cameras:\n  left: {id: L}\n  right: {id: R}\n"
      "head:\n  vehicle_from_base: {translation_m: [1, 0, 0.5]}\n  tilt_from_camera: {translation_m: [0.1, "
      "0, 0]}\n",
      "rig.yaml", "/rigs");
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_TRUE(rig->head);
}

TEST(HeadSection, IsRefusedByAProgramThatCannotFollowAMovingHeadWithItsName) {
  auto fixed = parse_head("");
  ASSERT_TRUE(fixed) << fixed.error().message;
  EXPECT_TRUE(require_fixed_cameras(*fixed, "ravon-replay"));
  auto moving = parse_head(
      "head:\n"
      "  vehicle_from_base: {translation_m: [1, 0, 0.5]}\n"
      "  tilt_from_camera: {translation_m: [0.1, 0, 0]}\n");
  ASSERT_TRUE(moving) << moving.error().message;
  const auto refused = require_fixed_cameras(*moving, "ravon-replay");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, hal::ErrorCode::kConfig);
  EXPECT_THAT(refused.error().message, HasSubstr("ravon-replay does not follow yet"));
}

}  // namespace head_section_test
}  // namespace ravon::rig

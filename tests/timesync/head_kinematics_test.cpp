#include "timesync/head_kinematics.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ravon::timesync {
namespace {

using ::testing::HasSubstr;

constexpr double kRadPerDegree = std::numbers::pi / 180;

hal::RigidTransform rigid_of(const Eigen::Isometry3d& isometry) {
  hal::RigidTransform transform;
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column)
      transform.rotation[static_cast<std::size_t>(3 * row + column)] = isometry(row, column);
    transform.translation[static_cast<std::size_t>(row)] = isometry(row, 3);
  }
  return transform;
}

// The camera's optical axis (z) along the tilt stage's x, its image x along the stage's -y.
constexpr std::array<double, 9> kLooksAlongX{0, 0, 1, -1, 0, 0, 0, -1, 0};

TEST(HeadKinematics, PanningLeftAndTiltingDownPutsTheCameraWhereWorkedOutByHand) {
  hal::PanTiltChain chain;
  chain.vehicle_from_base.translation = {1, 0, 0.5};  // 1 m forward, 0.5 m up
  chain.pan_from_tilt_joint.translation = {0.05, 0,
                                           0.2};  // the tilt joint 5 cm ahead of and 20 cm above the pan axis
  chain.tilt_from_camera = {kLooksAlongX, {0.1, 0, 0}};  // the camera 10 cm ahead of the tilt axis
  const Eigen::Isometry3d pose = vehicle_from_camera(chain, 90 * kRadPerDegree, 30 * kRadPerDegree);

  // Pan 90 degrees about z turns the head's forward (x) into the vehicle's left (+y), so the tilt joint sits
  // at (1, 0.05, 0.7). Tilt 30 degrees about the joint's y (now pointing backwards) dips the forward
  // direction: a point d ahead of the tilt axis lands d cos 30 further left and d sin 30 lower.
  const double c = std::sqrt(3.0) / 2, s = 0.5;
  const Eigen::Vector3d origin = pose * Eigen::Vector3d(0, 0, 0);
  EXPECT_NEAR(origin.x(), 1, 1e-12);
  EXPECT_NEAR(origin.y(), 0.05 + 0.1 * c, 1e-12);
  EXPECT_NEAR(origin.z(), 0.7 - 0.1 * s, 1e-12);
  // 2 m along the optical axis: 2.1 m ahead of the tilt axis.
  const Eigen::Vector3d ahead = pose * Eigen::Vector3d(0, 0, 2);
  EXPECT_NEAR(ahead.x(), 1, 1e-12);
  EXPECT_NEAR(ahead.y(), 0.05 + 2.1 * c, 1e-12);
  EXPECT_NEAR(ahead.z(), 0.7 - 2.1 * s, 1e-12);
  // 1 m to the image's right: looking left, the right is the vehicle's forward.
  const Eigen::Vector3d right = pose * Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR(right.x(), 2, 1e-12);
  EXPECT_NEAR(right.y(), 0.05 + 0.1 * c, 1e-12);
  EXPECT_NEAR(right.z(), 0.7 - 0.1 * s, 1e-12);
}

TEST(HeadKinematics, ZeroAnglesGiveTheFixedTransformsComposed) {
  Eigen::Isometry3d vehicle_from_base(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  vehicle_from_base.translation() = Eigen::Vector3d(1.2, -0.1, 0.8);
  Eigen::Isometry3d pan_from_tilt_joint(Eigen::AngleAxisd(-0.2, Eigen::Vector3d(0, 1, 1).normalized()));
  pan_from_tilt_joint.translation() = Eigen::Vector3d(0.02, 0.01, 0.15);
  Eigen::Isometry3d tilt_from_camera(Eigen::AngleAxisd(1.1, Eigen::Vector3d(3, -1, 2).normalized()));
  tilt_from_camera.translation() = Eigen::Vector3d(0.08, 0.06, -0.01);
  hal::PanTiltChain chain;
  chain.vehicle_from_base = rigid_of(vehicle_from_base);
  chain.pan_from_tilt_joint = rigid_of(pan_from_tilt_joint);
  chain.tilt_from_camera = rigid_of(tilt_from_camera);

  const Eigen::Isometry3d expected = vehicle_from_base * pan_from_tilt_joint * tilt_from_camera;
  EXPECT_TRUE(vehicle_from_camera(chain, 0, 0).isApprox(expected, 1e-12));
  EXPECT_FALSE(vehicle_from_camera(chain, 0.1, 0).isApprox(expected, 1e-6));
  EXPECT_FALSE(vehicle_from_camera(chain, 0, 0.1).isApprox(expected, 1e-6));
}

TEST(ValidatePanTiltChain, AcceptsTheDefaultChain) {
  const auto valid = validate(hal::PanTiltChain{});
  EXPECT_TRUE(valid) << valid.error().message;
}

TEST(ValidatePanTiltChain, RefusesAZeroOrNonUnitAxis) {
  hal::PanTiltChain zero;
  zero.pan_axis = {0, 0, 0};
  const auto zero_valid = validate(zero);
  ASSERT_FALSE(zero_valid);
  EXPECT_EQ(zero_valid.error().code, hal::ErrorCode::kConfig);
  EXPECT_THAT(zero_valid.error().message, HasSubstr("pan_axis must have unit length"));
  hal::PanTiltChain long_axis;
  long_axis.tilt_axis = {0, 1.001, 0};
  const auto long_valid = validate(long_axis);
  ASSERT_FALSE(long_valid);
  EXPECT_THAT(long_valid.error().message, HasSubstr("tilt_axis must have unit length"));
}

TEST(ValidatePanTiltChain, RefusesANonOrthonormalRotationOrAReflection) {
  hal::PanTiltChain scaled;
  scaled.tilt_from_camera.rotation = {1.1, 0, 0, 0, 1, 0, 0, 0, 1};
  const auto scaled_valid = validate(scaled);
  ASSERT_FALSE(scaled_valid);
  EXPECT_THAT(scaled_valid.error().message, HasSubstr("tilt_from_camera.rotation is not a rotation"));
  hal::PanTiltChain mirrored;
  mirrored.vehicle_from_base.rotation = {1, 0, 0, 0, 1, 0, 0, 0, -1};
  const auto mirrored_valid = validate(mirrored);
  ASSERT_FALSE(mirrored_valid);
  EXPECT_THAT(mirrored_valid.error().message, HasSubstr("vehicle_from_base.rotation is not a rotation"));
}

TEST(ValidatePanTiltChain, RefusesSwappedLimits) {
  hal::PanTiltChain chain;
  chain.tilt_min_rad = 0.2;
  chain.tilt_max_rad = -0.2;
  const auto valid = validate(chain);
  ASSERT_FALSE(valid);
  EXPECT_THAT(valid.error().message, HasSubstr("tilt limits are swapped"));
}

}  // namespace
}  // namespace ravon::timesync

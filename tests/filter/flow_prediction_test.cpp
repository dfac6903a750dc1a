// The prediction geometry: a known odometry delta moves a known landmark to a known pixel.
#include "vo/flow_prediction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "synthetic_tracks.hpp"
#include "vo/odometry_delta.hpp"

namespace {

using namespace ravon::vo;
using ravon::vo::testing::test_geometry;
using ravon::vo::testing::test_vehicle_from_camera;

TEST(CameraPrior, DrivingOneMetreForwardBringsAPointAheadOneMetreCloser) {
  OdometryDelta delta;
  delta.forward_m = 1.0;
  const MotionPrior prior = camera_prior(delta, test_vehicle_from_camera());
  const Eigen::Vector3d moved = prior.camera_delta * Eigen::Vector3d(0.4, -0.2, 10.0);
  EXPECT_NEAR(moved.x(), 0.4, 1e-12);
  EXPECT_NEAR(moved.y(), -0.2, 1e-12);
  EXPECT_NEAR(moved.z(), 9.0, 1e-12);
}

TEST(CameraPrior, TurningLeftMovesAPointAheadToTheRight) {
  constexpr double kYaw = 0.1;
  OdometryDelta delta;
  delta.yaw_rad = kYaw;
  Eigen::Isometry3d camera_at_vehicle_origin = test_vehicle_from_camera();
  camera_at_vehicle_origin.translation().setZero();
  const MotionPrior prior = camera_prior(delta, camera_at_vehicle_origin);
  const FlowPrediction p =
      predict_flow(test_geometry(), prior.camera_delta, prior.covariance, Eigen::Vector3d(0, 0, 10), 0);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.observation.u_left, 319.5 + 500 * std::tan(kYaw), 1e-9);
  EXPECT_NEAR(p.observation.v, 239.5, 1e-9);
}

TEST(CameraPrior, AHeadPanningLeftOnAStandingVehicleMovesAPointAheadToTheRightByItsLever) {
  // The camera 0.5 m ahead of the pan axis (the vehicle's z through its origin), 1.5 m up; a point 10 m
  // straight ahead of it. Panning by kPan leaves the point at (10.5 sin, 0, 10.5 cos - 0.5) in the camera.
  constexpr double kPan = 0.2;
  const Eigen::Isometry3d before = test_vehicle_from_camera();
  const Eigen::Isometry3d now = Eigen::AngleAxisd(kPan, Eigen::Vector3d::UnitZ()) * before;
  const MotionPrior prior = camera_prior(OdometryDelta{}, before, now);
  const FlowPrediction p =
      predict_flow(test_geometry(), prior.camera_delta, prior.covariance, Eigen::Vector3d(0, 0, 10), 0);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.observation.u_left, 319.5 + 500 * 10.5 * std::sin(kPan) / (10.5 * std::cos(kPan) - 0.5),
              1e-9);
  EXPECT_NEAR(p.observation.v, 239.5, 1e-9);
  // With one fixed extrinsic, the standing vehicle predicts no motion at all.
  const MotionPrior fixed = camera_prior(OdometryDelta{}, before);
  EXPECT_NEAR(
      predict_flow(test_geometry(), fixed.camera_delta, fixed.covariance, Eigen::Vector3d(0, 0, 10), 0)
          .observation.u_left,
      319.5, 1e-9);
}

TEST(CameraPrior, TheWheelsErrorDirectionsAreTheForwardDistanceAndTheYaw) {
  Eigen::Isometry3d camera_at_vehicle_origin = test_vehicle_from_camera();
  camera_at_vehicle_origin.translation().setZero();
  const MotionPrior prior = camera_prior(OdometryDelta{}, camera_at_vehicle_origin);
  Eigen::Matrix<double, 6, 2> expected = Eigen::Matrix<double, 6, 2>::Zero();
  expected(2, 0) = -1;  // further forward: points come closer along the optical axis
  expected(4, 1) = 1;   // more yaw to the left: the world turns about the camera's y axis (down)
  EXPECT_LT((prior.wheel_directions - expected).norm(), 1e-6) << prior.wheel_directions;
}

TEST(FlowPrediction, PredictsTheLeftPixelAndTheDisparityAtT) {
  OdometryDelta delta;
  delta.forward_m = 1.0;
  const MotionPrior prior = camera_prior(delta, test_vehicle_from_camera());
  const FlowPrediction p =
      predict_flow(test_geometry(), prior.camera_delta, prior.covariance, Eigen::Vector3d(1.0, 0.5, 10.0), 0);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.observation.u_left, 319.5 + 500.0 / 9.0, 1e-9);
  EXPECT_NEAR(p.observation.v, 239.5 + 250.0 / 9.0, 1e-9);
  EXPECT_NEAR(p.observation.u_left - p.observation.u_right, 500 * 0.3 / 9.0, 1e-9);
}

TEST(FlowPrediction, APointBehindTheCameraAtTIsNotPredicted) {
  OdometryDelta delta;
  delta.forward_m = 3.0;
  const MotionPrior prior = camera_prior(delta, test_vehicle_from_camera());
  EXPECT_FALSE(
      predict_flow(test_geometry(), prior.camera_delta, prior.covariance, Eigen::Vector3d(0, 0, 2.0), 0)
          .valid);
}

TEST(CameraPrior, TheCovarianceGrowsWithTheOdometrysCovarianceAndTheSampleAge) {
  OdometryDelta delta;
  delta.forward_m = 0.2;
  delta.interval_s = 0.1;
  delta.covariance = Eigen::Vector3d(1e-4, 1e-5, 1e-5).asDiagonal();
  const auto vfc = test_vehicle_from_camera();
  const double base = camera_prior(delta, vfc).covariance.trace();
  OdometryDelta noisier = delta;
  noisier.covariance *= 10;
  EXPECT_GT(camera_prior(noisier, vfc).covariance.trace(), base);
  OdometryDelta older = delta;
  older.age_s = 0.05;
  EXPECT_GT(camera_prior(older, vfc).covariance.trace(), base);
}

TEST(FlowPrediction, TheLandmarksDepthUncertaintyWidensThePixelCovariance) {
  OdometryDelta delta;
  delta.forward_m = 0.5;
  const MotionPrior prior = camera_prior(delta, test_vehicle_from_camera());
  const auto g = test_geometry();
  const Eigen::Matrix<double, 6, 6> zero = Eigen::Matrix<double, 6, 6>::Zero();
  const Eigen::Vector3d point(2, 1, 5);
  const auto exact = predict_flow(g, prior.camera_delta, zero, point, 0);
  const auto uncertain = predict_flow(g, prior.camera_delta, zero, point, stereo_depth_sigma(g, 5, 0.3));
  EXPECT_NEAR(exact.covariance.norm(), 0, 1e-12);
  EXPECT_GT(uncertain.covariance(0, 0), 1e-3);
  const Eigen::Vector3d disparity(1, 0, -1);
  EXPECT_GT(disparity.dot(uncertain.covariance * disparity), 1e-3);
}

}  // namespace

// A camera on a moving head: the head carries the camera sideways while the vehicle stands. Vision sees
// the camera move; the vehicle's pose stays put when each frame's extrinsics are given, with the wheels'
// prior (standing still) mapped through the extrinsics before and after, and in the window's wheel factor.
#include <gtest/gtest.h>

#include "synthetic.hpp"
#include "vo/odometry_delta.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::vo {
namespace {

class MovingHead : public ::testing::TestWithParam<Estimator> {
 protected:
  void SetUp() override {
    calibration_ = test::rectified_calibration();
    geometry_ = test::geometry_of(calibration_);
    scene_.far_texture = test::random_texture({geometry_.width, geometry_.height}, 41);
    scene_.near_texture = test::random_texture({geometry_.width, geometry_.height}, 42);
  }
  // Runs `frames` frames of the camera sliding `step_m` to the right per frame; `with_head`: each frame's
  // extrinsics and the wheels' standing prior are given, else neither.
  StepResult run(int frames, double step_m, bool with_head) {
    OdometryParams params;
    params.estimator = GetParam();
    auto vo = StereoOdometry::create(calibration_, params);
    EXPECT_TRUE(vo) << vo.error().message;
    cv::Mat left, right;
    StepResult last;
    Eigen::Isometry3d previous = Eigen::Isometry3d::Identity();
    for (int i = 0; i < frames; ++i) {
      test::render(scene_, geometry_, i * step_m, left, right);
      // The rig's body frame is its left camera at rest, so the head is the camera's own displacement.
      const Eigen::Isometry3d head(Eigen::Translation3d(i * step_m, 0, 0));
      OdometryDelta standing;
      standing.interval_s = 0.1;
      const MotionPrior prior =
          camera_prior(standing, vo->rectified_extrinsics(previous), vo->rectified_extrinsics(head));
      const bool first = i == 0;
      last = with_head ? vo->step(left, right, static_cast<std::uint64_t>(i), first ? nullptr : &prior, &head)
                       : vo->step(left, right, static_cast<std::uint64_t>(i));
      EXPECT_TRUE(last.ok) << i << ": " << to_string(last.failure);
      previous = head;
    }
    return last;
  }
  hal::StereoCalibration calibration_;
  StereoGeometry geometry_;
  test::PlaneScene scene_;
};

TEST_P(MovingHead, TheVehicleStandsWhileTheHeadCarriesTheCameraSideways) {
  constexpr int kFrames = 10;
  constexpr double kStep = 0.05;
  const StepResult last = run(kFrames, kStep, true);
  EXPECT_NEAR(last.camera_pose.translation().x(), (kFrames - 1) * kStep, 0.01);
  EXPECT_LT(last.vehicle_pose.translation().norm(), 0.01) << last.vehicle_pose.translation().transpose();
  EXPECT_LT(Eigen::AngleAxisd(last.vehicle_pose.linear()).angle() * test::kDegPerRad, 0.2);
  // The same images read through the fixed extrinsics: the head's motion is taken for the vehicle's.
  const StepResult fixed = run(kFrames, kStep, false);
  EXPECT_NEAR(fixed.vehicle_pose.translation().x(), (kFrames - 1) * kStep, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Estimators, MovingHead, ::testing::Values(Estimator::kTwoFrame, Estimator::kWindow),
                         [](const auto& param_info) {
                           return param_info.param == Estimator::kWindow ? "Window" : "TwoFrame";
                         });

}  // namespace
}  // namespace ravon::vo

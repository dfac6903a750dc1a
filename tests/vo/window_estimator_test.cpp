// The window estimator inside StereoOdometry (OdometryParams::estimator = kWindow) on rendered frames of a
// known scene: it follows the motion, reports what the window held, gives a covariance, fuses the wheel
// odometry where it is trusted and drops it where the filter distrusts it.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "synthetic.hpp"
#include "vo/odometry_delta.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::vo {
namespace {

// Keeps every track and says whether it trusts the prior, as the odometry gate does after its distrust.
class Trusting : public TrackFilter {
 public:
  explicit Trusting(bool trusted) : trusted_(trusted) {}
  void classify(std::span<const Correspondence>, const MotionPrior&, const StereoGeometry&,
                std::span<TrackClass> verdicts) override {
    std::fill(verdicts.begin(), verdicts.end(), TrackClass::kConsistent);
  }
  bool prior_trusted() const override { return trusted_; }

 private:
  bool trusted_;
};

class WindowEstimatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    calibration_ = test::rectified_calibration();
    geometry_ = test::geometry_of(calibration_);
    scene_.far_texture = test::random_texture({geometry_.width, geometry_.height}, 31);
    scene_.near_texture = test::random_texture({geometry_.width, geometry_.height}, 32);
  }
  StereoOdometry make(Estimator estimator) {
    OdometryParams params;
    params.estimator = estimator;
    auto vo = StereoOdometry::create(calibration_, params);
    EXPECT_TRUE(vo) << vo.error().message;
    return std::move(*vo);
  }
  // The wheels' prior for a camera step of `step_m` along +x (the rig's body frame is its left camera).
  MotionPrior wheels(const StereoOdometry& vo, double step_m) const {
    const Eigen::Isometry3d camera_motion(Eigen::Translation3d(step_m, 0, 0));
    const Eigen::Isometry3d vehicle =
        vo.vehicle_from_camera() * camera_motion * vo.vehicle_from_camera().inverse();
    OdometryDelta d;
    d.forward_m = vehicle.translation().x();
    d.left_m = vehicle.translation().y();
    d.covariance = Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal();
    d.interval_s = 0.1;
    MotionPrior prior = camera_prior(d, vo.vehicle_from_camera());
    return prior;
  }
  hal::StereoCalibration calibration_;
  StereoGeometry geometry_;
  test::PlaneScene scene_;
};

TEST_F(WindowEstimatorTest, FollowsASidewaysMotionAndGivesACovarianceThatGrows) {
  StereoOdometry vo = make(Estimator::kWindow);
  const double step_m = 0.05;
  cv::Mat left, right;
  StepResult last;
  double first_sigma = 0;
  for (int i = 0; i < 10; ++i) {
    test::render(scene_, geometry_, i * step_m, left, right);
    last = vo.step(left, right, static_cast<std::uint64_t>(i));
    ASSERT_TRUE(last.ok) << i << ": " << to_string(last.failure);
    if (i == 0) continue;
    const WindowReport& w = vo.report().window;
    EXPECT_TRUE(w.active) << i;
    EXPECT_GE(w.frames, 2) << i;
    EXPECT_LE(w.frames, OdometryParams{}.window.keyframes + 1) << i;
    EXPECT_GT(w.landmarks, 50) << i;
    EXPECT_GE(w.observations, w.landmarks) << i;
    EXPECT_FALSE(w.wheel_factor) << i;  // no odometry given
    ASSERT_TRUE(last.camera_covariance && last.vehicle_covariance) << i;
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(*last.camera_covariance);
    EXPECT_GT(eigen.eigenvalues().minCoeff(), 0) << i;
    if (i == 1) first_sigma = std::sqrt(last.camera_covariance->topLeftCorner<3, 3>().trace());
  }
  EXPECT_NEAR(last.camera_pose.translation().x(), 9 * step_m, 0.01);
  EXPECT_NEAR(last.camera_pose.translation().y(), 0.0, 0.01);
  EXPECT_NEAR(last.camera_pose.translation().z(), 0.0, 0.02);
  EXPECT_LT(Eigen::AngleAxisd(last.camera_pose.linear()).angle() * test::kDegPerRad, 0.2);
  EXPECT_GT(std::sqrt(last.camera_covariance->topLeftCorner<3, 3>().trace()), first_sigma);
}

TEST_F(WindowEstimatorTest, TheTwoFrameEstimatorGivesNoCovarianceAndNoWindowReport) {
  StereoOdometry vo = make(Estimator::kTwoFrame);
  cv::Mat left, right;
  for (int i = 0; i < 3; ++i) {
    test::render(scene_, geometry_, i * 0.05, left, right);
    const StepResult r = vo.step(left, right, static_cast<std::uint64_t>(i));
    ASSERT_TRUE(r.ok);
    EXPECT_FALSE(r.camera_covariance);
    EXPECT_FALSE(vo.report().window.active);
  }
}

TEST_F(WindowEstimatorTest, TheWheelFactorIsInWhereTheFilterTrustsTheOdometryAndAbsentWhereItDistrusts) {
  for (const bool trusted : {true, false}) {
    StereoOdometry vo = make(Estimator::kWindow);
    Trusting filter(trusted);
    vo.set_track_filter(&filter);
    cv::Mat left, right;
    for (int i = 0; i < 5; ++i) {
      test::render(scene_, geometry_, i * 0.05, left, right);
      const MotionPrior prior = wheels(vo, 0.05);
      ASSERT_TRUE(vo.step(left, right, static_cast<std::uint64_t>(i), i > 0 ? &prior : nullptr).ok) << i;
      if (i == 0) continue;
      const FrameReport& report = vo.report();
      EXPECT_EQ(report.prior_distrusted, !trusted) << i;
      EXPECT_EQ(report.window.wheel_factor, trusted) << i;
      EXPECT_EQ(report.window.wheel_weight, trusted ? 1.0 : 0.0) << i;
      EXPECT_EQ(report.window.wheel_factors > 0, trusted) << i;
    }
  }
}

TEST_F(WindowEstimatorTest, RefusesAWindowItCannotHold) {
  OdometryParams params;
  params.estimator = Estimator::kWindow;
  params.window.keyframes = 0;
  auto vo = StereoOdometry::create(calibration_, params);
  ASSERT_FALSE(vo);
  EXPECT_EQ(vo.error().code, hal::ErrorCode::kConfig);
  EXPECT_NE(vo.error().message.find("vo.window.keyframes"), std::string::npos) << vo.error().message;
}

}  // namespace
}  // namespace ravon::vo

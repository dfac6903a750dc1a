#include "vo/sliding_window.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "synthetic.hpp"
#include "vo/odometry_delta.hpp"

namespace ravon::vo {
namespace {

// A toy world: landmarks on a wall 10-30 m ahead, a camera driving forward along +z (the vehicle's x) at
// 0.5 m per frame with a slight turn, and exact stereo observations with a little noise.
class SlidingWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    vehicle_from_camera_.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    vehicle_from_camera_.translation() = Eigen::Vector3d(0.5, 0, 1.5);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> x(-15, 15), y(-4, 2), z(12, 40);
    for (int i = 0; i < 400; ++i) points_.emplace_back(x(rng), y(rng), z(rng));
  }

  Eigen::Isometry3d vehicle_step() const {
    OdometryDelta d;
    d.forward_m = 0.5;
    d.yaw_rad = 0.01;
    return vehicle_motion(d);
  }
  Eigen::Isometry3d truth(int frame) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    const Eigen::Isometry3d camera_step =
        vehicle_from_camera_.inverse() * vehicle_step() * vehicle_from_camera_;
    for (int i = 0; i < frame; ++i) pose = pose * camera_step;
    return pose;
  }
  MotionPrior wheels(double age_s = 0) const {
    OdometryDelta d;
    d.forward_m = 0.5;
    d.yaw_rad = 0.01;
    d.covariance = Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal();
    d.interval_s = 0.1;
    d.age_s = age_s;
    return camera_prior(d, vehicle_from_camera_);
  }
  std::optional<StereoObservation> observe(int frame, std::size_t point, double noise_px) {
    const Eigen::Vector3d p = truth(frame).inverse() * points_[point];
    if (p.z() < 1) return std::nullopt;
    StereoObservation o = geometry_.project(p, 0);
    if (o.u_left < 0 || o.u_left >= geometry_.width || o.v < 0 || o.v >= geometry_.height)
      return std::nullopt;
    std::normal_distribution<double> n(0, noise_px);
    o.u_left += n(rng_);
    o.v += n(rng_);
    o.u_right += n(rng_);
    return o;
  }
  // Feeds frame `frame` to the window starting from `start`, its landmarks seen from `keyframe`.
  WindowReport feed(SlidingWindow& window, int frame, int keyframe, const Eigen::Isometry3d& start,
                    const MotionPrior* prior, WindowSolution* solution = nullptr) {
    window.begin_frame(start, prior, vehicle_from_camera_);
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const auto then = observe(keyframe, i, 0.0), now = observe(frame, i, 0.3);
      if (then && now) window.observe(static_cast<std::uint32_t>(i), *then, *now);
    }
    WindowReport report;
    const WindowSolution s = window.solve(0, report);
    if (solution != nullptr) *solution = s;
    return report;
  }
  static double error_m(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return (a.translation() - b.translation()).norm();
  }

  StereoGeometry geometry_ = test::geometry_of(test::rectified_calibration());
  Eigen::Isometry3d vehicle_from_camera_ = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> points_;
  std::mt19937 rng_{9};
};

TEST_F(SlidingWindowTest, RefinesAPerturbedPoseAndHoldsTheOldestFixed) {
  SlidingWindow window(WindowParams{}, geometry_);
  window.reset(truth(0), Matrix6d::Zero(), vehicle_from_camera_);
  // As far off as a front end's estimate may be: a pixel or two.
  Vector6d off;
  off << 0.03, -0.02, 0.05, 0.002, -0.002, 0.001;
  WindowSolution s;
  const WindowReport report = feed(window, 1, 0, plus(truth(1), off), nullptr, &s);
  EXPECT_TRUE(report.active);
  EXPECT_EQ(report.frames, 2);
  EXPECT_GT(report.landmarks, 100);
  EXPECT_EQ(report.observations, report.landmarks);  // one frame besides the anchor
  EXPECT_FALSE(report.wheel_factor);
  EXPECT_EQ(report.wheel_weight, 0.0);
  EXPECT_LT(error_m(s.current, truth(1)), 0.01);
  EXPECT_LT(Eigen::AngleAxisd(s.current.linear().transpose() * truth(1).linear()).angle(), 1e-3);
  EXPECT_TRUE(s.keyframe.isApprox(truth(0), 1e-12)) << "the oldest pose is held fixed";
  // The covariance is that of a pose relative to the fixed one: positive, and small for 0.3 px of noise.
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(s.covariance);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0);
  EXPECT_LT(std::sqrt(s.covariance(2, 2)), 0.02);
}

TEST_F(SlidingWindowTest, KeyframesLeaveMidRunAndTheLandmarksMoveToTheNextAnchor) {
  WindowParams params;
  params.keyframes = 3;
  SlidingWindow window(params, geometry_);
  window.reset(truth(0), Matrix6d::Zero(), vehicle_from_camera_);
  Vector6d off;
  off << 0.05, 0.02, -0.05, 0.002, 0.001, -0.002;
  double first_sigma = 0, sigma = 0;
  for (int frame = 1; frame <= 10; ++frame) {
    const MotionPrior prior = wheels();
    WindowSolution s;
    const WindowReport report = feed(window, frame, frame - 1, plus(truth(frame), off), &prior, &s);
    ASSERT_TRUE(report.active) << frame;
    EXPECT_EQ(report.frames, std::min(frame, params.keyframes) + 1) << frame;
    EXPECT_LT(error_m(s.current, truth(frame)), 0.03) << frame;
    EXPECT_EQ(report.wheel_factors, report.frames - 1) << frame;
    sigma = std::sqrt(s.covariance.topLeftCorner<3, 3>().trace());
    if (frame == 1) first_sigma = sigma;
    window.end_frame(true);
    EXPECT_LE(window.frames(), params.keyframes);
  }
  EXPECT_GT(window.landmarks(), 100u);
  // The absolute uncertainty accumulates once the fixed pose has moved on.
  EXPECT_GT(sigma, 1.5 * first_sigma);
}

TEST_F(SlidingWindowTest, AFrameThatIsNotAKeyframeLeavesAndItsOdometryIsCarriedIntoTheNext) {
  SlidingWindow window(WindowParams{}, geometry_);
  window.reset(truth(0), Matrix6d::Zero(), vehicle_from_camera_);
  const MotionPrior prior = wheels();
  feed(window, 1, 0, truth(1), &prior);
  window.end_frame(false);
  EXPECT_EQ(window.frames(), 1);
  // Frame 2 against keyframe 0: the carried factor is the composition of both steps.
  Vector6d off;
  off << 0.3, 0, 0.3, 0, 0.02, 0;
  WindowSolution s;
  // No vision at all: the pose is the wheels' alone.
  window.begin_frame(plus(truth(2), off), &prior, vehicle_from_camera_);
  WindowReport report;
  s = window.solve(0, report);
  EXPECT_TRUE(report.active);
  EXPECT_TRUE(report.wheel_factor);
  EXPECT_EQ(report.observations, 0);
  EXPECT_LT(error_m(s.current, truth(2)), 0.01);
}

TEST_F(SlidingWindowTest, AFrameWithoutOdometryHasNoWheelFactorAndAnOldSampleIsDownWeighted) {
  SlidingWindow window(WindowParams{}, geometry_);
  window.reset(truth(0), Matrix6d::Zero(), vehicle_from_camera_);
  WindowReport report = feed(window, 1, 0, truth(1), nullptr);
  EXPECT_FALSE(report.wheel_factor);
  EXPECT_EQ(report.wheel_factors, 0);
  window.end_frame(true);
  const MotionPrior fresh = wheels(0.005);
  report = feed(window, 2, 1, truth(2), &fresh);
  EXPECT_TRUE(report.wheel_factor);
  EXPECT_EQ(report.wheel_weight, 1.0);
  window.end_frame(true);
  const MotionPrior old = wheels(0.08);
  report = feed(window, 3, 2, truth(3), &old);
  EXPECT_TRUE(report.wheel_factor);
  EXPECT_NEAR(report.wheel_weight, std::pow(WindowParams{}.full_weight_age_s / 0.08, 2), 1e-12);
  // A frame without odometry, and then no vision either: nothing constrains it and the start stands.
  window.end_frame(true);
  Vector6d off;
  off << 0.2, 0, 0, 0, 0, 0;
  window.begin_frame(plus(truth(4), off), nullptr, vehicle_from_camera_);
  const WindowSolution s = window.solve(0, report);
  EXPECT_FALSE(report.active);
  EXPECT_TRUE(s.current.isApprox(plus(truth(4), off), 1e-12));
}

TEST_F(SlidingWindowTest, TheWheelsPullAPoseThatVisionLeavesLooseAlongTheirDirection) {
  // Only far landmarks: vision fixes rotation well and forward translation poorly; the wheels help.
  for (auto& p : points_) p.z() = 150;
  WindowParams params;
  SlidingWindow with(params, geometry_);
  params.wheel_factor = false;
  SlidingWindow without(params, geometry_);
  const MotionPrior prior = wheels();
  WindowSolution s_with, s_without;
  for (SlidingWindow* w : {&with, &without}) w->reset(truth(0), Matrix6d::Zero(), vehicle_from_camera_);
  rng_.seed(3);
  feed(with, 1, 0, truth(1), &prior, &s_with);
  rng_.seed(3);
  feed(without, 1, 0, truth(1), &prior, &s_without);
  EXPECT_LT(s_with.covariance(2, 2), 0.5 * s_without.covariance(2, 2));
}

}  // namespace
}  // namespace ravon::vo

// The per-motion error that the sweeps' step logs and the relative pose errors share, each pose's error, and
// the KITTI segment metric per segment length.
#include "trajectory_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ravon::eval {
namespace {

Eigen::Isometry3d motion(double yaw_deg, const Eigen::Vector3d& t) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() =
      Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  m.translation() = t;
  return m;
}

TEST(MotionError, IsTheMotionLeftOnceTheTrueOneIsUndone) {
  const Eigen::Isometry3d truth = motion(5.0, {0.2, -0.1, 1.5});
  const Eigen::Isometry3d off = motion(1.0, {0.03, 0.0, -0.04});
  const MotionError e = motion_error(truth * off, truth);
  EXPECT_NEAR(e.translation_m, 0.05, 1e-12);
  EXPECT_NEAR(e.rotation_deg, 1.0, 1e-9);
  const MotionError none = motion_error(truth, truth);
  EXPECT_NEAR(none.translation_m, 0.0, 1e-12);
  EXPECT_NEAR(none.rotation_deg, 0.0, 1e-6);
}

TEST(MotionError, AveragedOverOneStepPairsItIsTheOneFrameRelativeError) {
  Trajectory truth{Eigen::Isometry3d::Identity()}, estimate{Eigen::Isometry3d::Identity()};
  double translation = 0, rotation = 0;
  for (int i = 1; i <= 4; ++i) {
    const Eigen::Isometry3d step = motion(2.0 * i, {0.1 * i, 0, 1.0});
    const Eigen::Isometry3d estimated_step = step * motion(0.5, {0.01 * i, 0.02, 0});
    truth.push_back(truth.back() * step);
    estimate.push_back(estimate.back() * estimated_step);
    const MotionError e = motion_error(estimated_step, step);
    translation += e.translation_m / 4;
    rotation += e.rotation_deg / 4;
  }
  const RelativeError rpe = relative_error(estimate, truth, 1);
  EXPECT_EQ(rpe.pairs, 4);
  EXPECT_NEAR(rpe.translation_m, translation, 1e-12);
  EXPECT_NEAR(rpe.rotation_deg, rotation, 1e-9);
}

// A straight drive of `metres` metres, a pose a metre, turning about y as it goes (the path stays straight).
Trajectory straight_drive(int metres) {
  Trajectory drive;
  for (int i = 0; i <= metres; ++i) drive.push_back(motion(0.5 * i, {static_cast<double>(i), 0, 0}));
  return drive;
}

// Every translation of `truth` scaled by `scale`: each motion's translation is off by (scale - 1) of it.
Trajectory scaled(const Trajectory& truth, double scale) {
  Trajectory out = truth;
  for (auto& pose : out) pose.translation() *= scale;
  return out;
}

TEST(SegmentErrors, AOnePercentScaleErrorIsOnePercentAtEveryLengthWithoutRotation) {
  const Trajectory truth = straight_drive(299), estimate = scaled(truth, 1.01);
  const std::vector<SegmentLengthError> errors = segment_errors(estimate, truth, segment_lengths(299));
  // 300 m and longer do not fit in 299 m: left out.
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_DOUBLE_EQ(errors[0].length_m, 100);
  EXPECT_EQ(errors[0].segments, 20);  // starting at poses 0, 10 .. 190
  EXPECT_DOUBLE_EQ(errors[1].length_m, 200);
  EXPECT_EQ(errors[1].segments, 10);
  for (const SegmentLengthError& e : errors) {
    EXPECT_NEAR(e.translation_percent, 1.0, 1e-9) << e.length_m << " m";
    EXPECT_NEAR(e.rotation_deg_per_m, 0.0, 1e-6) << e.length_m << " m";
  }
  const TrajectoryMetrics metrics = evaluate(estimate, truth);
  ASSERT_TRUE(metrics.kitti_segments.has_value());
  EXPECT_EQ(metrics.kitti_segments->segments, 30);
  EXPECT_NEAR(metrics.kitti_segments->translation_percent, 1.0, 1e-9);
}

TEST(SegmentErrors, AHeadingErrorShowsAsRotationPerMetreOfTheSegment) {
  const Trajectory truth = straight_drive(120);
  Trajectory estimate = truth;
  for (std::size_t i = 0; i < estimate.size(); ++i)
    estimate[i] = estimate[i] * motion(0.01 * static_cast<double>(i), {0, 0, 0});
  const std::vector<SegmentLengthError> errors = segment_errors(estimate, truth, {10.0, 100.0});
  ASSERT_EQ(errors.size(), 2u);
  // 0.01 deg a metre of heading error, whichever the length.
  EXPECT_NEAR(errors[0].rotation_deg_per_m, 0.01, 1e-6);
  EXPECT_NEAR(errors[1].rotation_deg_per_m, 0.01, 1e-6);
}

TEST(SegmentLengths, KittisLengthsFrom100MetresAndTenthsOfAShorterPath) {
  EXPECT_EQ(segment_lengths(100), (std::vector<double>{100, 200, 300, 400, 500, 600, 700, 800}));
  EXPECT_EQ(segment_lengths(5000), segment_lengths(100));
  EXPECT_EQ(segment_lengths(40), (std::vector<double>{4, 8, 12, 16, 20, 24, 28, 32}));
  EXPECT_TRUE(segment_errors(straight_drive(10), straight_drive(10), segment_lengths(0)).empty());
}

TEST(PoseErrors, EachPoseAgainstTheTruthAfterAnchoringAndTheirRmsIsTheAte) {
  Trajectory truth = straight_drive(20), estimate = truth;
  for (std::size_t i = 0; i < estimate.size(); ++i)
    estimate[i].translation().y() += 0.1 * static_cast<double>(i);
  // Both moved away from the origin alike: anchoring takes it out.
  const Eigen::Isometry3d away = motion(30.0, {5, -2, 7});
  for (auto* t : {&truth, &estimate}) {
    for (auto& pose : *t) pose = away * pose;
  }
  const std::vector<MotionError> errors = pose_errors(estimate, truth);
  ASSERT_EQ(errors.size(), 21u);
  double sum_sq = 0;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    EXPECT_NEAR(errors[i].translation_m, 0.1 * static_cast<double>(i), 1e-9) << i;
    EXPECT_NEAR(errors[i].rotation_deg, 0.0, 1e-5) << i;  // acos near 1 resolves no finer
    sum_sq += errors[i].translation_m * errors[i].translation_m;
  }
  EXPECT_NEAR(std::sqrt(sum_sq / 21.0), evaluate(estimate, truth).ate_rmse_m, 1e-9);
}

}  // namespace
}  // namespace ravon::eval

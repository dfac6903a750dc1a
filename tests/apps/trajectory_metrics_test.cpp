// The per-motion error that the sweeps' step logs and the relative pose errors share.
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

}  // namespace
}  // namespace ravon::eval

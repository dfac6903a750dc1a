#include "timesync/se2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ravon::timesync {
namespace {

void expect_pose_near(const hal::Pose2& a, const hal::Pose2& b, double tolerance = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(wrap_angle(a.yaw - b.yaw), 0.0, tolerance);
}

TEST(Se2, BetweenUndoesCompose) {
  const hal::Pose2 a{1.0, -2.0, 0.7};
  const hal::Pose2 increment{0.3, 0.1, -0.2};
  expect_pose_near(between(a, compose(a, increment)), increment);
  expect_pose_near(compose(a, inverse(a)), hal::Pose2{});
}

TEST(Se2, InterpolatesAlongTheArcOfAConstantTurn) {
  // A quarter circle of radius 2 around (0, 2), driven forward with a constant turn rate.
  const hal::Pose2 start{0, 0, 0};
  const hal::Pose2 end{2, 2, std::numbers::pi / 2};
  const hal::Pose2 half = interpolate(start, end, 0.5);
  const double angle = std::numbers::pi / 4;
  expect_pose_near(half, hal::Pose2{2 * std::sin(angle), 2 - 2 * std::cos(angle), angle});
  expect_pose_near(interpolate(start, end, 0.0), start);
  expect_pose_near(interpolate(start, end, 1.0), end);
}

TEST(Se2, InterpolatesAcrossTheAngleWrap) {
  const hal::Pose2 a{0, 0, std::numbers::pi - 0.1};
  const hal::Pose2 b{0, 0, -std::numbers::pi + 0.1};
  EXPECT_NEAR(std::abs(interpolate(a, b, 0.5).yaw), std::numbers::pi, 1e-9);
}

TEST(Se2, DeltaCovarianceIsTheIncrementsCovariance) {
  // from has its own uncertainty; to = from * increment adds the increment's, rotated into the world.
  const hal::Pose2 from{1, 1, std::numbers::pi / 2};
  const Covariance3 from_cov{0.01, 0, 0, 0, 0.02, 0, 0, 0, 0.001};
  const hal::Pose2 increment{1, 0, 0};
  const hal::Pose2 to = compose(from, increment);
  const Covariance3 increment_cov{0.04, 0, 0, 0, 0.0025, 0, 0, 0, 0.0004};
  // Cov(to) = J Cov(from) J^T + R Cov(inc) R^T, built here by hand for this geometry.
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  Covariance3 to_cov{};
  const double j[9] = {1, 0, -dy, 0, 1, dx, 0, 0, 1};
  const double r[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          to_cov[a * 3 + b] += j[a * 3 + k] * from_cov[k * 3 + l] * j[b * 3 + l];
          to_cov[a * 3 + b] += r[a * 3 + k] * increment_cov[k * 3 + l] * r[b * 3 + l];
        }
  const Covariance3 recovered = between_covariance(from, from_cov, to, to_cov);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(recovered[i], increment_cov[i], 1e-12) << i;
}

}  // namespace
}  // namespace ravon::timesync

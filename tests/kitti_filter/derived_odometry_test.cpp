// The wheel odometry derived from ground truth: exact planar deltas without errors, each error where the
// model puts it, repeatable by seed, and a covariance that matches the noise it adds.
#include "derived_odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ravon::kitti_filter {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// A KITTI camera pose (x right, y down, z forward) at time t: moved `forward` and `right`, `down`, and
// turned left by `yaw` (about the vehicle's up axis, the camera's -y).
hal::StampedPose camera_pose(std::int64_t t_ns, double forward, double right, double yaw, double down = 0) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  hal::StampedPose p;
  p.t_ns = t_ns;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.pose.rotation[static_cast<std::size_t>(3 * i + j)] = r(i, j);
  }
  p.pose.translation = {right, down, forward};
  return p;
}

DerivedOdometryOptions exact() {
  DerivedOdometryOptions o;
  o.scale_error = 0;
  o.yaw_rate_sigma_rad_s = 0;
  o.tick_m = 0;
  o.time_offset_s = 0.0;
  return o;
}

// q seen from p, both (forward, left, yaw) in the plane.
Eigen::Vector3d planar_relative(const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const double c = std::cos(p.z()), s = std::sin(p.z());
  return {c * (q.x() - p.x()) + s * (q.y() - p.y()), -s * (q.x() - p.x()) + c * (q.y() - p.y()),
          q.z() - p.z()};
}

const std::vector<hal::StampedPose> kTurn = {camera_pose(0, 0, 0, 0), camera_pose(100 * kMs, 1.0, 0.2, 0.05),
                                             camera_pose(200 * kMs, 2.1, 0.3, 0.12, 0.05)};

TEST(DerivedOdometry, WithoutErrorsGivesThePlanarTrueMotion) {
  auto odometry = DerivedOdometry::create(kTurn, exact());
  ASSERT_TRUE(odometry) << odometry.error().message;
  auto first = odometry->delta(0, 100 * kMs);
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_NEAR(first->forward_m, 1.0, 1e-9);
  EXPECT_NEAR(first->left_m, -0.2, 1e-9);  // the camera moved right
  EXPECT_NEAR(first->yaw_rad, 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(first->interval_s, 0.1);
  // The second pose pair also drops 5 cm of height: planar odometry does not see it.
  auto second = odometry->delta(100 * kMs, 200 * kMs);
  ASSERT_TRUE(second) << second.error().message;
  const Eigen::Vector3d expected = planar_relative({1.0, -0.2, 0.05}, {2.1, -0.3, 0.12});
  EXPECT_NEAR(second->forward_m, expected.x(), 1e-9);
  EXPECT_NEAR(second->left_m, expected.y(), 1e-9);
  EXPECT_NEAR(second->yaw_rad, expected.z(), 1e-9);
}

TEST(DerivedOdometry, ScaleErrorLengthensEveryDistance) {
  DerivedOdometryOptions o = exact();
  o.scale_error = 0.02;
  auto odometry = DerivedOdometry::create(kTurn, o);
  ASSERT_TRUE(odometry) << odometry.error().message;
  auto d = odometry->delta(0, 100 * kMs);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_NEAR(d->forward_m, 1.02, 1e-9);
  EXPECT_NEAR(d->left_m, -0.204, 1e-9);
  EXPECT_NEAR(d->yaw_rad, 0.05, 1e-9);  // the wheel radius does not turn the vehicle
}

TEST(DerivedOdometry, EncoderTicksTruncateTheDistance) {
  DerivedOdometryOptions o = exact();
  o.tick_m = 0.01;
  auto odometry = DerivedOdometry::create({camera_pose(0, 0, 0, 0), camera_pose(100 * kMs, 1.2345, 0, 0)}, o);
  ASSERT_TRUE(odometry) << odometry.error().message;
  auto d = odometry->delta(0, 100 * kMs);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_NEAR(d->forward_m, 1.23, 1e-9);
}

TEST(DerivedOdometry, TimeOffsetShiftsTheInterpolation) {
  // Accelerating straight ahead: forward = 5 t^2.
  std::vector<hal::StampedPose> truth;
  for (int i = 0; i <= 5; ++i) truth.push_back(camera_pose(i * 100 * kMs, 5 * std::pow(0.1 * i, 2), 0, 0));
  DerivedOdometryOptions o = exact();
  auto on_time = DerivedOdometry::create(truth, o);
  o.time_offset_s = 0.010;
  auto late = DerivedOdometry::create(truth, o);
  ASSERT_TRUE(on_time && late);
  EXPECT_DOUBLE_EQ(late->time_offset_s(), 0.010);
  // The sample stamped 300 ms tells where the vehicle was at 290 ms: 0.2 + 0.9 * (0.45 - 0.2).
  EXPECT_NEAR(on_time->pose_at(300 * kMs).x, 0.45, 1e-9);
  EXPECT_NEAR(late->pose_at(300 * kMs).x, 0.425, 1e-9);
  auto d = late->delta(200 * kMs, 300 * kMs);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_NEAR(d->forward_m, 0.425 - 0.185, 1e-9);  // 190 -> 290 ms
}

TEST(DerivedOdometry, SameSeedRepeatsAndAnotherSeedDiffers) {
  DerivedOdometryOptions o;
  o.seed = 5;
  auto a = DerivedOdometry::create(kTurn, o);
  auto b = DerivedOdometry::create(kTurn, o);
  o.seed = 6;
  auto c = DerivedOdometry::create(kTurn, o);
  ASSERT_TRUE(a && b && c);
  for (const auto* odometry : {&*a, &*b, &*c}) {
    EXPECT_GE(odometry->time_offset_s(), 0.005);
    EXPECT_LE(odometry->time_offset_s(), 0.020);
  }
  EXPECT_EQ(a->time_offset_s(), b->time_offset_s());
  EXPECT_NE(a->time_offset_s(), c->time_offset_s());
  const auto da = a->delta(0, 200 * kMs), db = b->delta(0, 200 * kMs), dc = c->delta(0, 200 * kMs);
  ASSERT_TRUE(da && db && dc);
  EXPECT_EQ(da->forward_m, db->forward_m);
  EXPECT_EQ(da->yaw_rad, db->yaw_rad);
  EXPECT_NE(da->yaw_rad, dc->yaw_rad);
}

TEST(DerivedOdometry, CovarianceMatchesTheNoiseItAdds) {
  // Straight at constant speed, the clock offset known to be zero and no ticks: the yaw-rate noise alone
  // moves the yaw and the scale error alone the distance.
  const std::vector<hal::StampedPose> straight = {camera_pose(0, 0, 0, 0), camera_pose(100 * kMs, 1.0, 0, 0),
                                                  camera_pose(200 * kMs, 2.0, 0, 0)};
  DerivedOdometryOptions o;
  o.time_offset_s = 0.0;
  o.tick_m = 0;
  double sum2 = 0, predicted = 0;
  constexpr int kSeeds = 400;
  for (int seed = 0; seed < kSeeds; ++seed) {
    o.seed = static_cast<std::uint64_t>(seed);
    auto odometry = DerivedOdometry::create(straight, o);
    ASSERT_TRUE(odometry);
    auto d = odometry->delta(50 * kMs, 150 * kMs);
    ASSERT_TRUE(d);
    sum2 += d->yaw_rad * d->yaw_rad;
    predicted = d->covariance(2, 2);
    EXPECT_NEAR(d->covariance(0, 0), std::pow(0.02 * d->forward_m, 2), 1e-9);
  }
  EXPECT_NEAR(predicted, 10 * std::pow(o.yaw_rate_sigma_rad_s * 0.01, 2), 1e-12);  // 10 samples
  EXPECT_NEAR(std::sqrt(sum2 / kSeeds), std::sqrt(predicted), 0.1 * std::sqrt(predicted));
}

TEST(DerivedOdometry, RefusesBadInput) {
  EXPECT_FALSE(DerivedOdometry::create({camera_pose(0, 0, 0, 0)}));
  EXPECT_FALSE(DerivedOdometry::create({camera_pose(0, 0, 0, 0), camera_pose(0, 1, 0, 0)}));
  DerivedOdometryOptions o;
  o.rate_hz = 0;
  EXPECT_FALSE(DerivedOdometry::create(kTurn, o));
  auto odometry = DerivedOdometry::create(kTurn);
  ASSERT_TRUE(odometry);
  const auto outside = odometry->delta(0, 900 * kMs);
  ASSERT_FALSE(outside);
  EXPECT_NE(outside.error().message.find("outside the samples"), std::string::npos);
}

}  // namespace
}  // namespace ravon::kitti_filter

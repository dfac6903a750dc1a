// What ravon-vo puts on /vo/odom and /vo/status, from the pose records alone: the covariance (the window
// estimator's, or the drift model's accumulated one), the twist and its covariance, and when a status is due.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "published_odometry.hpp"
#include "vo_status_report.hpp"

namespace ravon::apps {
namespace {

using drivers::dds::VoHealth;
using drivers::dds::VoPose;

PoseRecord at(std::int64_t t_ns, const Eigen::Isometry3d& vehicle_pose) {
  PoseRecord record;
  record.t_ns = t_ns;
  record.vehicle_pose = vehicle_pose;
  record.vo_ok = true;
  return record;
}

Eigen::Isometry3d pose(double x, double y, double yaw) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, y, 0);
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

vo::Matrix6d matrix(const std::array<double, 36>& row_major) {
  vo::Matrix6d m;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) m(i, j) = row_major[static_cast<std::size_t>(i * 6 + j)];
  }
  return m;
}

void expect_positive_definite(const std::array<double, 36>& covariance, const char* what) {
  const vo::Matrix6d m = matrix(covariance);
  EXPECT_LT((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-15) << what << " is not symmetric";
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<vo::Matrix6d>(m).eigenvalues().minCoeff(), 0) << what;
  for (const double c : covariance) EXPECT_TRUE(std::isfinite(c)) << what;
}

TEST(PublishedOdometry, TwoFrameEstimatorAccumulatesTheDriftModelAndGivesTheTwist) {
  const DriftModel drift;
  PublishedOdometry odometry(drift);
  const VoPose first = odometry.next(at(1'000'000'000, pose(0, 0, 0)));
  EXPECT_FALSE(first.twist) << "no interval yet";
  expect_positive_definite(first.covariance, "the first pose's covariance");
  EXPECT_LE(first.covariance[0], 2 * drivers::dds::kMinPoseVariance);

  // 1 m straight ahead in 0.1 s, then 1 m more.
  const VoPose second = odometry.next(at(1'100'000'000, pose(1, 0, 0)));
  ASSERT_TRUE(second.twist);
  EXPECT_NEAR(second.twist->linear[0], 10, 1e-9);
  EXPECT_NEAR(second.twist->linear[1], 0, 1e-9);
  EXPECT_NEAR(second.twist->angular[2], 0, 1e-9);
  EXPECT_NEAR(second.covariance[0], drift.translation_variance_per_m, 1e-8) << "x after 1 m";
  EXPECT_NEAR(second.covariance[35], drift.rotation_variance_per_m, 1e-8) << "rot z after 1 m";
  EXPECT_NEAR(second.twist->covariance[0], drift.translation_variance_per_m / 0.01, 1e-6)
      << "the step's variance over the interval squared";
  expect_positive_definite(second.twist->covariance, "the twist covariance");

  const VoPose third = odometry.next(at(1'200'000'000, pose(2, 0, 0)));
  EXPECT_NEAR(third.covariance[0], 2 * drift.translation_variance_per_m, 1e-8) << "x grows with the distance";
  // The heading's uncertainty after the first metre moves the second metre sideways: y (row 1) gains
  // rot z's variance times 1 m squared, and y and rot z correlate.
  EXPECT_NEAR(third.covariance[7], 2 * drift.translation_variance_per_m + drift.rotation_variance_per_m,
              1e-8);
  EXPECT_NEAR(third.covariance[1 * 6 + 5], drift.rotation_variance_per_m, 1e-8);
  expect_positive_definite(third.covariance, "the accumulated covariance");
  for (const double c : third.covariance) EXPECT_NE(c, -1) << "never unknown";
}

TEST(PublishedOdometry, TheTwistIsInTheVehicleFrame) {
  PublishedOdometry odometry;
  (void)odometry.next(at(0, pose(5, 5, M_PI / 2)));                                 // facing +y
  const VoPose moved = odometry.next(at(500'000'000, pose(5, 6, M_PI / 2 + 0.1)));  // 1 m forward
  ASSERT_TRUE(moved.twist);
  EXPECT_NEAR(moved.twist->linear[0], 2, 1e-9) << "forward, not along the world's y";
  EXPECT_NEAR(moved.twist->linear[1], 0, 1e-9);
  EXPECT_NEAR(moved.twist->angular[2], 0.2, 1e-9);
}

TEST(PublishedOdometry, TheWindowsCovarianceGoesOutAsItIsAndCarriesOnThroughACameraGap) {
  PublishedOdometry odometry;
  vo::Matrix6d window = vo::Matrix6d::Zero();
  window.diagonal() << 1e-4, 2e-4, 3e-4, 4e-6, 5e-6, 6e-6;
  window(0, 5) = window(5, 0) = 1e-6;
  PoseRecord first = at(0, pose(0, 0, 0));
  first.vehicle_covariance = window;
  const VoPose out = odometry.next(first);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j)
      EXPECT_NEAR(out.covariance[static_cast<std::size_t>(i * 6 + j)], window(i, j), 1e-15) << i << "," << j;
  }

  PoseRecord second = at(100'000'000, pose(0.5, 0, 0));
  vo::Matrix6d grown = window;
  grown.diagonal().head<3>().array() += 1e-4;
  second.vehicle_covariance = grown;
  const VoPose next = odometry.next(second);
  EXPECT_NEAR(next.covariance[0], grown(0, 0), 1e-15);
  ASSERT_TRUE(next.twist);
  expect_positive_definite(next.twist->covariance, "the window's twist covariance");

  PoseRecord lost = at(200'000'000, pose(1, 0, 0));
  lost.camera_lost = true;
  const VoPose bridged = odometry.next(lost);
  EXPECT_GT(bridged.covariance[0], grown(0, 0)) << "carried on from the window's, and grown";
  EXPECT_LT(bridged.covariance[0], grown(0, 0) + 0.01);
  expect_positive_definite(bridged.covariance, "the bridged covariance");
}

TEST(VoStatusReport, HealthFollowsTheRecord) {
  PoseRecord record = at(0, pose(0, 0, 0));
  record.odometry.reason = odometry_input::NoPrior::kNone;
  record.report.tracked = 200;
  record.report.inliers = 150;
  record.wrong_flow = 20;
  record.ingest_to_pose_ns = 31'000'000;
  drivers::dds::VoStatus status = vo_status_of(record);
  EXPECT_EQ(status.health, VoHealth::kOk);
  EXPECT_EQ(status.tracked, 200u);
  EXPECT_EQ(status.inliers, 150u);
  EXPECT_EQ(status.wrong_flow, 20u);
  EXPECT_FALSE(status.vision_only);
  EXPECT_EQ(status.receive_to_pose_ns, 31'000'000);

  record.report.prior_distrusted = true;
  EXPECT_EQ(vo_status_of(record).health, VoHealth::kDegraded);
  EXPECT_TRUE(vo_status_of(record).prior_distrusted);
  record.camera_lost = true;
  EXPECT_EQ(vo_status_of(record).health, VoHealth::kOdometryFallback);
  record.odometry.reason = odometry_input::NoPrior::kSilent;
  EXPECT_EQ(vo_status_of(record).health, VoHealth::kLost);
  EXPECT_TRUE(vo_status_of(record).vision_only);
}

TEST(VoStatusReport, DueOnTheFirstOnEveryChangeAndOnceASecond) {
  StatusSchedule schedule;
  drivers::dds::VoStatus status;
  status.stamp = hal::SystemTime{10'000'000'000};
  EXPECT_TRUE(schedule.due(status)) << "the first";
  status.stamp.ns += 100'000'000;
  status.inliers = 99;
  EXPECT_FALSE(schedule.due(status)) << "counts alone are no change of state";
  status.stamp.ns += 100'000'000;
  status.vision_only = true;
  EXPECT_TRUE(schedule.due(status));
  status.stamp.ns += 100'000'000;
  status.health = VoHealth::kDegraded;
  EXPECT_TRUE(schedule.due(status));
  status.stamp.ns += 100'000'000;
  EXPECT_FALSE(schedule.due(status));
  status.stamp.ns += 900'000'000;
  EXPECT_TRUE(schedule.due(status)) << "a second after the last sent";
  status.stamp.ns += 500'000'000;
  EXPECT_FALSE(schedule.due(status));
}

}  // namespace
}  // namespace ravon::apps
